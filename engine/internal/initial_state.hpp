#pragma once
// Initial configurations: non-overlapping positions (random insertion or a lattice) and Gaussian
// velocities with zero total momentum. Internal to the engine.

#include <cstdint>
#include <vector>

#include "engine/rng.hpp"
#include "engine/vec2.hpp"
#include "engine/world_def.hpp"

namespace vg {

struct InitialState {
    std::vector<Vec2> position;
    std::vector<Vec2> velocity;
    std::vector<double> omega;
    std::vector<std::uint32_t> species;
};

// Throws std::invalid_argument (naming the parameter to change) when the disks cannot be placed.
InitialState make_initial_state(const WorldDef& resolved, Rng& rng);

}  // namespace vg
