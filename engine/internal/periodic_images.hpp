#pragma once
// Separations at the nearest periodic image, rounded exactly as the pair scan rounds them; shared
// by the collision resolver (dynamics.cpp) and the validation (validation.cpp).

#include "engine/internal/world_state.hpp"
#include "engine/vec2.hpp"

namespace vg {

// ri - rj at the nearest periodic image (resolver and validation), rounded as the pair scan
// rounds it: the image is applied to ri first,
// (ri - l) - rj, not to the difference, (ri - rj) - l. The approach test at contact must agree
// bit for bit with the prediction made right after it: if they differ, a grazing pair across a
// periodic side is "approaching, in contact" for the scan (collide now) and "receding" for the
// resolver (no impulse), and the same collision comes back at the same instant forever.
inline double scan_difference(double ri, double rj, double l) {
    const double d = ri - rj;
    if (d > 0.5 * l) return (ri - l) - rj;
    if (d < -0.5 * l) return (ri + l) - rj;
    return d;
}
inline Vec2 contact_separation(const WorldState& s, Vec2 ri, Vec2 rj) {
    return {scan_difference(ri.x, rj.x, s.lx),
            s.periodic_y ? scan_difference(ri.y, rj.y, s.ly) : ri.y - rj.y};
}

}  // namespace vg
