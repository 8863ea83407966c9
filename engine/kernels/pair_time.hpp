#pragma once
// Time to contact of two disks in free flight (relative motion is linear, with or without a common
// gravity field). A pure function: kNever when they never touch.

#include <cmath>

#include "engine/never.hpp"
#include "engine/vec2.hpp"

namespace vg {

// dr = r_i - r_j and dv = v_i - v_j at the same instant; sigma = (sigma_i + sigma_j) / 2.
// Contact when |dr + dv t| = sigma with the pair approaching (dr . dv < 0). Uses the
// cancellation-free root c / (-b + sqrt(disc)). A pair already overlapping by rounding and
// approaching collides at once (t = 0); a receding pair never does.
inline double pair_collision_time(Vec2 dr, Vec2 dv, double sigma) {
    const double b = dot(dr, dv);
    if (b >= 0.0) return kNever;
    const double c = norm2(dr) - sigma * sigma;
    if (c <= 0.0) return 0.0;
    const double a = norm2(dv);
    const double disc = b * b - a * c;
    if (disc <= 0.0) return kNever;
    return c / (-b + std::sqrt(disc));
}

}  // namespace vg
