#pragma once
// Initial configurations: non-overlapping positions (random insertion or a lattice) and Gaussian
// velocities with zero total momentum. Internal to the engine.

#include <cstdint>
#include <functional>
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

// Throws std::invalid_argument (naming the parameter to change) when the disks cannot be placed,
// and Stopped (world.hpp) when `stop` answers true (asked every few thousand placement attempts).
InitialState make_initial_state(
    const WorldDef& resolved, Rng& rng, const std::function<bool()>& stop = [] { return false; });

}  // namespace vg
