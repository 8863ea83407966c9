// Binary collision laws against the paper's eqs. (1)-(3) (smooth) and Appendix A (rough).
#include <gtest/gtest.h>

#include <cmath>

#include "engine/kernels/collision_law.hpp"

using vg::Vec2;

namespace {

struct Case {
    double m1, m2, alpha;
};

Vec2 unit(double angle) {
    return {std::cos(angle), std::sin(angle)};
}

}  // namespace

class SmoothLaw : public ::testing::TestWithParam<Case> {};

TEST_P(SmoothLaw, ConservesMomentumScalesNormalVelocityAndLosesClosedFormEnergy) {
    const Case c = GetParam();
    const Vec2 n = unit(0.7);
    const vg::PairState pre{{0.3, -1.1}, {-0.8, 0.4}, 0.0, 0.0};
    const auto out = vg::collide_smooth(pre, n, c.m1, c.m2, c.alpha);
    // Eq. (3): total linear momentum is conserved.
    const Vec2 p_pre = c.m1 * pre.v1 + c.m2 * pre.v2;
    const Vec2 p_post = c.m1 * out.post.v1 + c.m2 * out.post.v2;
    EXPECT_NEAR(p_post.x, p_pre.x, 1e-15 * (c.m1 + c.m2) * 4);
    EXPECT_NEAR(p_post.y, p_pre.y, 1e-15 * (c.m1 + c.m2) * 4);
    // Eqs. (1)-(2): the normal relative velocity is reversed and scaled by alpha ...
    const double gn = vg::dot(pre.v1 - pre.v2, n);
    ASSERT_LT(gn, 0.0);
    EXPECT_NEAR(vg::dot(out.post.v1 - out.post.v2, n), -c.alpha * gn, 1e-14);
    // ... and the tangential one is unchanged.
    const Vec2 t{-n.y, n.x};
    EXPECT_NEAR(vg::dot(out.post.v1 - out.post.v2, t), vg::dot(pre.v1 - pre.v2, t), 1e-14);
    // Energy loss (1 - alpha^2) mu (g.n)^2 / 2 with the reduced mass mu.
    const double mu = c.m1 * c.m2 / (c.m1 + c.m2);
    const double e_pre = 0.5 * (c.m1 * vg::norm2(pre.v1) + c.m2 * vg::norm2(pre.v2));
    const double e_post = 0.5 * (c.m1 * vg::norm2(out.post.v1) + c.m2 * vg::norm2(out.post.v2));
    const double expected = 0.5 * (1.0 - c.alpha * c.alpha) * mu * gn * gn;
    EXPECT_NEAR(e_pre - e_post, expected, 1e-13);
    EXPECT_NEAR(out.energy_loss, expected, 1e-15);
    // Eq. (3): the impulse is the momentum change of particle 1.
    EXPECT_NEAR(out.impulse.x, c.m1 * (out.post.v1.x - pre.v1.x), 1e-14);
}

INSTANTIATE_TEST_SUITE_P(MassesAndRestitutions, SmoothLaw,
                         ::testing::Values(Case{1, 1, 1.0}, Case{1, 1, 0.9}, Case{1, 3, 0.7},
                                           Case{5, 0.2, 0.0}, Case{2.5, 1, 0.95}));

class RoughLaw : public ::testing::TestWithParam<double> {};

TEST_P(RoughLaw, ConservesLinearAndAngularMomentumAboutAnyPoint) {
    const double alpha_t = GetParam();
    vg::PairParams p{1.0, 3.0, 1.0, 1.4, 0.5 * 1.0 * 1.0 / 4, 0.5 * 3.0 * 1.4 * 1.4 / 4, 0.8, alpha_t};
    const Vec2 n = unit(-0.4);
    const double sigma12 = 0.5 * (p.sigma1 + p.sigma2);
    const Vec2 r2{0.7, -0.2};
    const Vec2 r1 = r2 + sigma12 * n;  // n = (r1 - r2) / |r1 - r2|, eq. (A1)
    const vg::PairState pre{{0.2, 0.9}, {-0.5, 1.2}, 2.0, -1.5};
    const auto out = vg::collide_rough(pre, n, p);
    const Vec2 lin_pre = p.m1 * pre.v1 + p.m2 * pre.v2, lin_post = p.m1 * out.post.v1 + p.m2 * out.post.v2;
    EXPECT_NEAR(lin_post.x, lin_pre.x, 1e-14);
    EXPECT_NEAR(lin_post.y, lin_pre.y, 1e-14);
    for (const Vec2 origin : {Vec2{0, 0}, Vec2{5.0, -3.0}, Vec2{-10.0, 7.5}}) {
        auto l = [&](const vg::PairState& s) {
            return p.m1 * vg::cross(r1 - origin, s.v1) + p.m2 * vg::cross(r2 - origin, s.v2) +
                   p.inertia1 * s.w1 + p.inertia2 * s.w2;
        };
        EXPECT_NEAR(l(out.post), l(pre), 1e-13) << "about origin " << origin.x << "," << origin.y;
    }
    // (A8), (A9): contact-point velocity reversed by alpha (normal) and alpha_t (tangential).
    auto contact = [&](const vg::PairState& s) {
        return s.v1 - s.v2 - vg::cross(0.5 * p.sigma1 * s.w1 + 0.5 * p.sigma2 * s.w2, n);
    };
    const Vec2 g = contact(pre), g2 = contact(out.post);
    const Vec2 t{-n.y, n.x};
    EXPECT_NEAR(vg::dot(g2, n), -p.alpha * vg::dot(g, n), 1e-13);
    EXPECT_NEAR(vg::dot(g2, t), -alpha_t * vg::dot(g, t), 1e-13);
    // Closed-form loss: mu/2 [(1 - alpha^2) g_n^2 + (1 - alpha_t^2) g_t^2 / (mu k_t)] with the
    // tangential effective inverse mass k_t of (A11).
    const double mu = p.m1 * p.m2 / (p.m1 + p.m2);
    const double kt =
        1 / p.m1 + 1 / p.m2 + p.sigma1 * p.sigma1 / (4 * p.inertia1) + p.sigma2 * p.sigma2 / (4 * p.inertia2);
    const double gn = vg::dot(g, n), gt = vg::dot(g, t);
    const double expected =
        0.5 * mu * (1 - p.alpha * p.alpha) * gn * gn + 0.5 * (1 - alpha_t * alpha_t) * gt * gt / kt;
    EXPECT_NEAR(out.energy_loss, expected, 1e-13);
}

INSTANTIATE_TEST_SUITE_P(TangentialRestitutions, RoughLaw, ::testing::Values(-0.8, -0.2, 0.0, 0.5, 1.0));

TEST(RoughLawLimits, ElasticSmoothAndPerfectlyRoughConserveEnergy) {
    for (double at : {-1.0, 1.0}) {
        vg::PairParams p{1.0, 1.0, 1.0, 1.0, 0.125, 0.125, 1.0, at};
        const auto out = vg::collide_rough({{1.0, 0.3}, {-0.5, -0.2}, 3.0, 1.0}, unit(2.9), p);
        EXPECT_NEAR(out.energy_loss, 0.0, 1e-14) << "alpha_t = " << at;
    }
}

// (A7): only the tangential impulse has a torque about a disk's centre (n x n = 0). Taken from the
// whole impulse, the rounding of n x (normal part), ~1e-16, is multiplied by sigma / (2 I) ~ 1/q:
// at q = 1e-30 a head-on impact spun the disks at ~1e14 and an elastic, perfectly rough collision
// created energy from nothing.
TEST(RoughLawLimits, TorqueComesFromTheTangentialImpulseAloneEvenAtTinyInertia) {
    const double q = 1e-30;
    vg::PairParams p{1.0, 1.0, 1.0, 1.0, q / 4, q / 4, 1.0, 1.0};
    auto energy = [&](const vg::PairState& s) {
        return 0.5 * (norm2(s.v1) + norm2(s.v2)) + 0.5 * p.inertia1 * (s.w1 * s.w1 + s.w2 * s.w2);
    };
    for (double angle = 0.1; angle < 3.0; angle += 0.37) {  // most n are not along an axis and round
        SCOPED_TRACE(angle);
        const Vec2 n = unit(angle);
        const auto head_on = vg::collide_rough({n * -0.7, n * 0.6, 0.0, 0.0}, n, p);
        EXPECT_LT(std::abs(head_on.post.w1), 1e-3);
        const vg::PairState pre{{1.0, 0.3}, {-0.5, -0.2}, 0.0, 0.0};
        const auto oblique = vg::collide_rough(pre, n, p);
        EXPECT_LT(std::abs(oblique.post.w1), 1e3);  // the tangential kick spins them by O(|g_t|)
        EXPECT_NEAR(energy(oblique.post), energy(pre), 1e-12 * energy(pre));
    }
}

TEST(RoughLawLimits, SmoothLimitIsBitIdenticalToEquationsOneAndTwo) {
    vg::PairParams p{1.0, 2.0, 1.0, 1.0, 0.125, 0.25, 0.9, -1.0};
    const vg::PairState pre{{0.4, -0.3}, {-0.6, 0.5}, 0.7, -0.2};
    const auto rough = vg::collide_rough(pre, unit(0.3), p);
    const auto smooth = vg::collide_smooth(pre, unit(0.3), p.m1, p.m2, p.alpha);
    EXPECT_EQ(rough.post.v1, smooth.post.v1);
    EXPECT_EQ(rough.post.v2, smooth.post.v2);
    EXPECT_EQ(rough.post.w1, pre.w1);
    EXPECT_EQ(rough.post.w2, pre.w2);
}
