#pragma once
// Binary collision laws of the paper: smooth disks, eqs. (1)-(3), and rough disks with a
// tangential restitution coefficient, Appendix A eqs. (A1)-(A12). Pure functions of the
// pre-collision state.

#include "engine/vec2.hpp"

namespace vg {

struct PairState {
    Vec2 v1, v2;      // translational velocities
    double w1 = 0.0;  // angular velocities (about z)
    double w2 = 0.0;
};

struct PairParams {
    double m1 = 1.0, m2 = 1.0;
    double sigma1 = 1.0, sigma2 = 1.0;
    double inertia1 = 0.125, inertia2 = 0.125;  // I_i = q_i m_i sigma_i^2 / 4
    double alpha = 1.0;                         // normal restitution alpha_12 in [0, 1]
    double alpha_t = -1.0;                      // tangential restitution alpha'_12 in [-1, 1]; -1 = smooth
};

struct CollisionOutcome {
    PairState post;
    Vec2 impulse;  // Delta P = m1 (v1' - v1), eq. (A3)
    double energy_loss = 0.0;
};

// Smooth disks, eqs. (1)-(2). n is the unit vector along r1 - r2 (eq. A1; the smooth law is
// even in n). Spins are untouched.
inline CollisionOutcome collide_smooth(const PairState& pre, Vec2 n, double m1, double m2, double alpha) {
    const double mu = m1 * m2 / (m1 + m2);
    const double gn = dot(pre.v1 - pre.v2, n);
    const Vec2 dp = (-mu * (1.0 + alpha) * gn) * n;  // eq. (3) with the sign of particle 1
    CollisionOutcome out;
    out.post.v1 = pre.v1 + dp * (1.0 / m1);
    out.post.v2 = pre.v2 - dp * (1.0 / m2);
    out.post.w1 = pre.w1;
    out.post.w2 = pre.w2;
    out.impulse = dp;
    out.energy_loss = 0.5 * (1.0 - alpha * alpha) * mu * gn * gn;
    return out;
}

// Rough disks, Appendix A. The contact-point relative velocity is (A2)
//   g = v1 - v2 - (sigma1/2 w1 + sigma2/2 w2) z x n,
// and Delta P reverses g_n with alpha (A8) and g_t with alpha' (A9). With unequal inertia factors
// the tangential effective mass generalises (A11): Delta g_t = Delta P_t k_t with
//   k_t = 1/m1 + 1/m2 + sigma1^2/(4 I1) + sigma2^2/(4 I2),
// which is (1/m1 + 1/m2)(1 + 1/q) when q1 = q2 = q, recovering (A12). alpha' = -1 returns the
// smooth law bit for bit (no tangential impulse is computed at all).
inline CollisionOutcome collide_rough(const PairState& pre, Vec2 n, const PairParams& p) {
    if (p.alpha_t == -1.0) return collide_smooth(pre, n, p.m1, p.m2, p.alpha);
    const double mu = p.m1 * p.m2 / (p.m1 + p.m2);
    const Vec2 g = pre.v1 - pre.v2 - cross(0.5 * p.sigma1 * pre.w1 + 0.5 * p.sigma2 * pre.w2, n);
    const double gn = dot(pre.v1 - pre.v2, n);  // (w x n) . n = 0 exactly in exact arithmetic
    const Vec2 gt = g - dot(g, n) * n;
    const double kt = 1.0 / p.m1 + 1.0 / p.m2 + p.sigma1 * p.sigma1 / (4.0 * p.inertia1) +
                      p.sigma2 * p.sigma2 / (4.0 * p.inertia2);
    const Vec2 dp_t = (-(1.0 + p.alpha_t) / kt) * gt;
    const Vec2 dp = (-mu * (1.0 + p.alpha) * gn) * n + dp_t;
    CollisionOutcome out;
    out.post.v1 = pre.v1 + dp * (1.0 / p.m1);
    out.post.v2 = pre.v2 - dp * (1.0 / p.m2);
    // (A7): w_i' = w_i - sigma_i/(2 I_i) (n x Delta P), a scalar in 2D. Only the tangential
    // impulse has a torque: n x (n x ...) of the normal part is zero exactly, but not in rounding,
    // and sigma/(2 I) ~ 1/q amplifies that rounding into spin (and energy) from nothing at small q.
    const double nxdp = cross(n, dp_t);
    out.post.w1 = pre.w1 - p.sigma1 / (2.0 * p.inertia1) * nxdp;
    out.post.w2 = pre.w2 - p.sigma2 / (2.0 * p.inertia2) * nxdp;
    out.impulse = dp;
    const double e_pre = 0.5 * (p.m1 * norm2(pre.v1) + p.m2 * norm2(pre.v2) + p.inertia1 * pre.w1 * pre.w1 +
                                p.inertia2 * pre.w2 * pre.w2);
    const double e_post =
        0.5 * (p.m1 * norm2(out.post.v1) + p.m2 * norm2(out.post.v2) +
               p.inertia1 * out.post.w1 * out.post.w1 + p.inertia2 * out.post.w2 * out.post.w2);
    out.energy_loss = e_pre - e_post;
    return out;
}

}  // namespace vg
