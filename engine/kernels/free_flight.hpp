#pragma once
// Free flight between events: straight lines, or parabolas under gravity g along -y. Pure
// functions; the times return +infinity when the height is never reached. Pair collision times
// need none of this: two disks in the same field move in straight lines relative to each other.

#include <cmath>

#include "engine/never.hpp"
#include "engine/vec2.hpp"

namespace vg {

inline Vec2 flight_position(Vec2 r, Vec2 v, double dt, double g) {
    return {r.x + v.x * dt, r.y + v.y * dt - 0.5 * g * dt * dt};
}

inline Vec2 flight_velocity(Vec2 v, double dt, double g) {
    return {v.x, v.y - g * dt};
}

// Time until the height has risen by h >= 0, moving up at vy (first passage).
inline double time_to_rise(double h, double vy, double g) {
    if (vy <= 0.0) return kNever;
    if (h <= 0.0) return 0.0;
    const double disc = vy * vy - 2.0 * g * h;
    if (disc < 0.0) return kNever;  // turns back below that height
    return 2.0 * h / (vy + std::sqrt(disc));
}

// Time until the height has dropped by h >= 0.
inline double time_to_fall(double h, double vy, double g) {
    if (h <= 0.0)
        return vy < 0.0 || (vy == 0.0 && g > 0.0)
                   ? 0.0
                   : (g > 0.0 ? 2.0 * vy / g
                              : kNever);  // at rest on it: 0, forever (the World stops on a stalled clock)
    if (g == 0.0) return vy < 0.0 ? h / -vy : kNever;
    const double root = std::sqrt(vy * vy + 2.0 * g * h);
    return vy <= 0.0 ? 2.0 * h / (root - vy) : (vy + root) / g;  // both forms free of cancellation
}

}  // namespace vg
