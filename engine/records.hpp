#pragma once
// What the engine reports: per-event records handed to observers, and running counters.

#include <cstdint>

#include "engine/vec2.hpp"

namespace vg {

// One resolved pair collision. Positions are at contact, with r_j taken as the periodic image
// nearest to r_i (so r_i - r_j = sigma_ij n). Impulse is the momentum change of particle i, eq. (3).
struct CollisionRecord {
    double time = 0.0;
    std::uint32_t i = 0, j = 0;
    Vec2 r_i, r_j;
    Vec2 v_i_pre, v_j_pre, v_i_post, v_j_post;
    double w_i_pre = 0.0, w_j_pre = 0.0, w_i_post = 0.0, w_j_post = 0.0;  // angular velocities
    Vec2 impulse;                                                         // Delta p_i = -Delta p_j
    double energy_loss = 0.0;  // kinetic energy (translational + rotational) dissipated, >= 0
};

enum class WallSide : std::uint8_t { Bottom = 0, Top = 1 };

struct WallRecord {
    double time = 0.0;
    std::uint32_t i = 0;
    WallSide side = WallSide::Bottom;
    Vec2 r;  // centre at contact
    Vec2 v_pre, v_post;
    double energy_change = 0.0;  // energy given to the particle by the wall (may be < 0)
    double impulse_y = 0.0;      // momentum given to the particle, m (v'_y - v_y)
    double impulse_x = 0.0;      // m (v'_x - v_x): non-zero only for a thermal wall redrawing v_x
    double wall_y = 0.0;         // height of the wall surface at contact (moves for sinusoidal walls)
};

struct Counters {
    std::uint64_t events = 0;        // events popped from the calendar, stale ones included
    std::uint64_t stale_events = 0;  // popped but invalidated (partner changed since prediction)
    std::uint64_t collisions = 0;    // resolved pair collisions
    std::uint64_t wall_hits = 0;
    std::uint64_t cell_crossings = 0;
    std::uint64_t kicks = 0;         // white-noise driving kicks
    std::uint64_t tc_elastic = 0;    // collisions made elastic by the TC model
    std::uint64_t validations = 0;   // whole-system checks passed (engine.validate_every)
    double energy_injected = 0.0;    // net energy given by the walls
    double energy_driven = 0.0;      // net energy given by homogeneous driving (kicks, drift removal)
    double energy_dissipated = 0.0;  // lost in pair collisions
    // Sum of |energy change| over wall hits and driving: the gross exchange with the energy sources.
    // A thermal wall both gives and takes, so with an elastic gas the net injection averages to zero
    // and only this sets the scale of an energy balance.
    double energy_exchanged = 0.0;
    double wall_impulse_y[2] = {0.0, 0.0};  // momentum given by bottom [0] and top [1] walls
    double virial =
        0.0;  // sum over collisions (each once) of r_ij . Delta p_i: P V = N T + virial / (2 t) in 2D
};

// Non-owning listener: the World calls it for each event; the caller keeps it alive while
// registered. Calls happen on the thread that advances the World.
class EventObserver {
  public:
    virtual ~EventObserver() = default;
    virtual void on_collision(const CollisionRecord&) {}
    virtual void on_wall(const WallRecord&) {}
};

}  // namespace vg
