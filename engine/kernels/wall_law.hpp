#pragma once
// Particle-wall laws of paper III.A and their hit times. Pure functions (the thermal wall takes
// the random stream explicitly). The walls sit at y = 0 (bottom) and y = ly (top); a particle of
// diameter sigma touches them when its centre is at sigma/2 or ly - sigma/2.

#include <cmath>

#include "engine/kernels/free_flight.hpp"
#include "engine/rng.hpp"
#include "engine/vec2.hpp"

namespace vg {

// Time until the centre at height y, moving with vy (gravity g along -y), reaches the bottom
// contact height y_contact, and the top one.
inline double bottom_wall_time(double y, double vy, double y_contact, double g = 0.0) {
    return time_to_fall(y - y_contact, vy, g);
}

inline double top_wall_time(double y, double vy, double y_contact, double g = 0.0) {
    return time_to_rise(y_contact - y, vy, g);
}

// Specular, elastic reflection.
inline Vec2 elastic_wall(Vec2 v) {
    return {v.x, -v.y};
}

// Sawtooth vibrating wall, paper III.A(2): the wall always moves into the gas at speed v0 when a
// particle meets it, v_y' = 2 v_wall - v_y with v_wall = +v0 at the bottom and -v0 at the top;
// v_x unchanged. The energy given, m/2 (v_y'^2 - v_y^2), equals v_wall * Delta p_y.
inline Vec2 sawtooth_wall(Vec2 v, double wall_velocity) {
    return {v.x, 2.0 * wall_velocity - v.y};
}

// Thermal wall, paper III.A(1). The paper prints the outgoing density as
// v/sqrt(T0) exp[-v^2/(2 sqrt(T0))], which is not normalised and has the wrong dimensions: we read
// it as the flux-weighted Maxwellian P(v) = (m v / T0) exp(-m v^2 / (2 T0)), v > 0, which is what a
// wall in equilibrium at T0 emits (its mean is sqrt(pi T0 / (2 m))). Sampled by inversion:
// v = sqrt(-2 (T0/m) ln U), U in (0, 1]. direction = +1 at the bottom, -1 at the top.
inline double thermal_wall_normal_speed(Rng& rng, double temperature, double mass) {
    return std::sqrt(-2.0 * (temperature / mass) * std::log(rng.uniform_pos()));
}

inline Vec2 thermal_wall(Vec2 v, double direction, double temperature, double mass, bool redraw_tangential,
                         Rng& rng) {
    Vec2 out{v.x, direction * thermal_wall_normal_speed(rng, temperature, mass)};
    if (redraw_tangential) out.x = std::sqrt(temperature / mass) * rng.normal();
    return out;
}

}  // namespace vg
