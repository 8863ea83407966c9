// The engine's random streams (engine/rng.hpp): xoshiro256** seeded through splitmix64, one
// derived stream per consumer. What the physics needs of them: reproducible bits, independent
// streams, and the right distributions.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <vector>

#include "engine/rng.hpp"

namespace {

// xoshiro256** as published by Blackman and Vigna, written out independently of engine/rng.cpp.
std::uint64_t reference_next(vg::Rng::State& s) {
    auto rotl = [](std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); };
    const std::uint64_t result = rotl(s[1] * 5, 7) * 9;
    const std::uint64_t t = s[1] << 17;
    s[2] ^= s[0];
    s[3] ^= s[1];
    s[1] ^= s[2];
    s[0] ^= s[3];
    s[2] ^= t;
    s[3] = rotl(s[3], 45);
    return result;
}

}  // namespace

TEST(Rng, NextIsXoshiro256StarStarOnTheFourWordState) {
    vg::Rng rng(2024);
    vg::Rng::State ref = rng.state();
    for (int k = 0; k < 1000; ++k) ASSERT_EQ(rng.next_u64(), reference_next(ref)) << "draw " << k;
    EXPECT_EQ(rng.state(), ref);
}

TEST(Rng, SameSeedGivesTheSameStreamAndAStateRestoreResumesIt) {
    vg::Rng a(42), b(42);
    for (int k = 0; k < 100; ++k) ASSERT_EQ(a.next_u64(), b.next_u64());
    const vg::Rng::State saved = a.state();
    std::vector<double> first;
    for (int k = 0; k < 100; ++k) first.push_back(a.normal());
    vg::Rng c(7);
    c.set_state(saved);
    for (int k = 0; k < 100; ++k) ASSERT_EQ(c.normal(), first[k]);
}

TEST(Rng, StreamsWithDifferentIdsAreIndependentAndReproducible) {
    const std::uint64_t seed = 1;
    EXPECT_EQ(vg::derive_seed(seed, 2), vg::derive_seed(seed, 2));
    EXPECT_NE(vg::derive_seed(seed, 1), vg::derive_seed(seed, 2));
    EXPECT_NE(vg::derive_seed(seed, 1), vg::derive_seed(seed + 1, 1));
    // Uncorrelated: the sample correlation of paired uniforms from streams 1..4 stays within
    // 5 standard errors (1 / sqrt(n)) of zero, for neighbouring ids and neighbouring seeds.
    const int n = 200000;
    auto correlation = [n](vg::Rng x, vg::Rng y) {
        double sx = 0, sy = 0, sxx = 0, syy = 0, sxy = 0;
        for (int k = 0; k < n; ++k) {
            const double u = x.uniform(), v = y.uniform();
            sx += u;
            sy += v;
            sxx += u * u;
            syy += v * v;
            sxy += u * v;
        }
        const double cov = sxy / n - sx / n * sy / n;
        return cov / std::sqrt((sxx / n - sx / n * sx / n) * (syy / n - sy / n * sy / n));
    };
    for (std::uint64_t id = 1; id < 4; ++id) {
        EXPECT_LT(
            std::abs(correlation(vg::Rng(vg::derive_seed(seed, id)), vg::Rng(vg::derive_seed(seed, id + 1)))),
            5.0 / std::sqrt(n))
            << "streams " << id << " and " << id + 1;
        EXPECT_LT(std::abs(correlation(vg::Rng(vg::derive_seed(id, 1)), vg::Rng(vg::derive_seed(id + 1, 1)))),
                  5.0 / std::sqrt(n))
            << "seeds " << id << " and " << id + 1;
    }
}

TEST(Rng, UniformIsInTheUnitIntervalWithMeanAHalfAndVarianceATwelfth) {
    vg::Rng rng(5);
    const int n = 400000;
    double s = 0, s2 = 0;
    for (int k = 0; k < n; ++k) {
        const double u = rng.uniform(), p = rng.uniform_pos();
        ASSERT_GE(u, 0.0);
        ASSERT_LT(u, 1.0);
        ASSERT_GT(p, 0.0);  // safe in a logarithm
        ASSERT_LE(p, 1.0);
        s += u;
        s2 += u * u;
    }
    const double mean = s / n, var = s2 / n - mean * mean;
    EXPECT_NEAR(mean, 0.5, 5.0 * std::sqrt(1.0 / 12.0 / n));
    // Standard error of a sample variance: sqrt((mu_4 - sigma^4) / n), mu_4 = 1/80, sigma^4 = 1/144.
    EXPECT_NEAR(var, 1.0 / 12.0, 5.0 * std::sqrt(1.0 / 180.0 / n));
}

TEST(Rng, NormalHasZeroMeanUnitVarianceAndGaussianKurtosis) {
    vg::Rng rng(9);
    const int n = 400000;
    double s = 0, s2 = 0, s4 = 0;
    for (int k = 0; k < n; ++k) {
        const double x = rng.normal();
        s += x;
        s2 += x * x;
        s4 += x * x * x * x;
    }
    EXPECT_NEAR(s / n, 0.0, 5.0 / std::sqrt(n));
    EXPECT_NEAR(s2 / n, 1.0, 5.0 * std::sqrt(2.0 / n));   // Var(x^2) = 2
    EXPECT_NEAR(s4 / n, 3.0, 5.0 * std::sqrt(96.0 / n));  // Var(x^4) = 105 - 9
}
