#pragma once
// What the engine reports about each event it resolves: a pair collision (CollisionRecord) or a
// wall hit (WallRecord), handed to every EventObserver (event_observer.hpp) as it happens.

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

}  // namespace vg
