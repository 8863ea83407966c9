#pragma once
// A self-contained picture of the World at one time: plain arrays the renderer and the
// observables read without touching the engine. Taking one never changes the trajectory.

#include <cstdint>
#include <string>
#include <vector>

#include "engine/counters.hpp"
#include "engine/vec2.hpp"
#include "engine/world_def.hpp"

namespace vg {

struct SpeciesInfo {
    std::string name;
    double mass = 1.0;
    double diameter = 1.0;
    double inertia = 0.125;  // moment of inertia I = q m sigma^2 / 4
};

struct Snapshot {
    double time = 0.0;
    double lx = 0.0, ly = 0.0;
    WallKind bottom = WallKind::Sawtooth, top = WallKind::Sawtooth;
    double wall_y[2] = {0.0, 0.0};  // current wall surfaces (sinusoidal walls move)
    // How far each wall can move out of [0, ly]: below 0 (bottom) and above ly (top), i.e. the
    // amplitude A of a sinusoidal wall, 0 for a fixed wall. Constant over a run, so a picture laid
    // out over [y_min(), y_max()] holds every wall position without jumping from frame to frame.
    double wall_reach[2] = {0.0, 0.0};
    std::vector<SpeciesInfo> species;
    // One entry per particle, positions wrapped into [0, lx) x [0, ly).
    std::vector<Vec2> position;
    std::vector<Vec2> velocity;
    std::vector<double> omega;              // angular velocity (0 for smooth disks)
    std::vector<std::uint32_t> species_of;  // index into species
    Counters counters;

    std::size_t size() const { return position.size(); }
    double y_min() const { return -wall_reach[0]; }      // lowest height a wall or disk can reach
    double y_max() const { return ly + wall_reach[1]; }  // highest one
};

}  // namespace vg
