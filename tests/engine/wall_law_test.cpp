// Wall laws of paper III.A: sawtooth (vibrating) wall and thermal wall.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "engine/kernels/wall_law.hpp"
#include "engine/never.hpp"

using vg::Vec2;

TEST(SawtoothWall, ReflectsAboutTheWallVelocityAndKeepsVx) {
    EXPECT_EQ(vg::sawtooth_wall({0.3, -0.5}, 1.0), (Vec2{0.3, 2.5}));     // bottom: v' = 2 v0 - v
    EXPECT_EQ(vg::sawtooth_wall({-0.2, 0.7}, -1.0), (Vec2{-0.2, -2.7}));  // top: v' = -2 v0 - v
}

TEST(SawtoothWall, InjectsWallVelocityTimesMomentumTransfer) {
    const double m = 2.5;
    for (double vy : {-0.01, -0.7, -3.0}) {
        for (double v0 : {0.5, 1.0, 2.0}) {
            const Vec2 v{0.4, vy};
            const Vec2 out = vg::sawtooth_wall(v, v0);
            const double de = 0.5 * m * (vg::norm2(out) - vg::norm2(v));
            const double dpy = m * (out.y - v.y);
            EXPECT_NEAR(de, v0 * dpy, 1e-12 * std::abs(de));
            EXPECT_GT(out.y, 0.0);  // always leaves the wall
        }
    }
}

TEST(ElasticWall, IsSpecular) {
    EXPECT_EQ(vg::elastic_wall({0.3, -0.5}), (Vec2{0.3, 0.5}));
}

TEST(WallTimes, ContactWhenTheCentreReachesOneRadius) {
    EXPECT_DOUBLE_EQ(vg::bottom_wall_time(2.5, -1.0, 0.5), 2.0);
    EXPECT_EQ(vg::bottom_wall_time(2.5, 1.0, 0.5), vg::kNever);
    EXPECT_DOUBLE_EQ(vg::top_wall_time(8.0, 0.5, 9.5), 3.0);
    EXPECT_EQ(vg::top_wall_time(8.0, -0.5, 9.5), vg::kNever);
}

TEST(ThermalWall, OutgoingNormalSpeedIsFluxMaxwellian) {
    // P(v) = (m v / T0) exp(-m v^2 / (2 T0)): mean sqrt(pi T0 / (2 m)), <v^2> = 2 T0 / m.
    const double t0 = 1.7, m = 0.6;
    vg::Rng rng(12345);
    const int n = 100000;
    double sum = 0, sum2 = 0;
    int below_median = 0;
    const double median = std::sqrt(2.0 * t0 / m * std::log(2.0));
    for (int k = 0; k < n; ++k) {
        const Vec2 out = vg::thermal_wall({0.25, -0.3}, 1.0, t0, m, false, rng);
        ASSERT_GT(out.y, 0.0);
        ASSERT_EQ(out.x, 0.25);  // v_x unaffected, as in the paper
        sum += out.y;
        sum2 += out.y * out.y;
        below_median += out.y < median;
    }
    const double mean = sum / n, var = sum2 / n - mean * mean;
    const double expected = std::sqrt(std::numbers::pi * t0 / (2.0 * m));
    EXPECT_NEAR(mean, expected, 4.0 * std::sqrt(var / n));
    EXPECT_NEAR(sum2 / n, 2.0 * t0 / m, 0.02 * 2.0 * t0 / m);
    EXPECT_NEAR(below_median, n / 2, 4.0 * std::sqrt(n / 4.0));
}

TEST(ThermalWall, TopWallSendsParticlesDownAndCanRedrawVx) {
    vg::Rng rng(7);
    const int n = 50000;
    double sx2 = 0;
    for (int k = 0; k < n; ++k) {
        const Vec2 out = vg::thermal_wall({5.0, 0.3}, -1.0, 2.0, 1.0, true, rng);
        ASSERT_LT(out.y, 0.0);
        sx2 += out.x * out.x;
    }
    EXPECT_NEAR(sx2 / n, 2.0, 0.05);  // v_x Gaussian at T0 / m
}
