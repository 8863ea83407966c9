// Time to contact of two disks in free flight: the smallest root of |dr + dv t| = sigma.
#include <gtest/gtest.h>

#include <cmath>

#include "engine/kernels/pair_time.hpp"
#include "engine/never.hpp"

using vg::Vec2;

TEST(PairTime, HeadOnApproachMeetsWhenGapCloses) {
    // Centres 3 apart, closing at 2: the gap of 3 - 1 = 2 closes at t = 1.
    EXPECT_DOUBLE_EQ(vg::pair_collision_time({3.0, 0.0}, {-2.0, 0.0}, 1.0), 1.0);
}

TEST(PairTime, RecedingOrMissingPairsNeverMeet) {
    EXPECT_EQ(vg::pair_collision_time({3.0, 0.0}, {2.0, 0.0}, 1.0), vg::kNever);
    EXPECT_EQ(vg::pair_collision_time({3.0, 0.0}, {0.0, 1.0}, 1.0), vg::kNever);
    // Impact parameter 1.5 > sigma: passes by.
    EXPECT_EQ(vg::pair_collision_time({3.0, 1.5}, {-1.0, 0.0}, 1.0), vg::kNever);
}

TEST(PairTime, OblongImpactSatisfiesContactCondition) {
    const Vec2 dr{4.0, 0.6}, dv{-1.3, -0.1};
    const double sigma = 1.2;
    const double t = vg::pair_collision_time(dr, dv, sigma);
    ASSERT_TRUE(std::isfinite(t));
    const Vec2 at = dr + t * dv;
    EXPECT_NEAR(vg::norm(at), sigma, 1e-12);
    EXPECT_LT(vg::dot(at, dv), 0.0);  // still approaching at contact: the first root
}

TEST(PairTime, OverlappingApproachingPairCollidesNow) {
    EXPECT_EQ(vg::pair_collision_time({0.999999, 0.0}, {-1.0, 0.0}, 1.0), 0.0);
    EXPECT_EQ(vg::pair_collision_time({0.999999, 0.0}, {1.0, 0.0}, 1.0), vg::kNever);
}
