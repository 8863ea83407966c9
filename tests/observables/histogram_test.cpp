// Histograms and moments on prescribed samples with known densities and moments.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "engine/observables/histogram.hpp"

using vg::obs::Histogram;
using vg::obs::Moments;

TEST(Histogram, UniformSamplesGiveFlatUnitDensity) {
    Histogram h(0.0, 1.0, 10);
    for (int k = 0; k < 1000; ++k) h.add((k + 0.5) / 1000.0);
    for (std::size_t b = 0; b < h.size(); ++b) EXPECT_NEAR(h.density(b), 1.0, 1e-12);
    EXPECT_DOUBLE_EQ(h.total(), 1000.0);
}

TEST(Histogram, OutOfRangeSamplesCountInTotalNotInBins) {
    Histogram h(0.0, 1.0, 4);
    h.add(-1.0);
    h.add(2.0);
    h.add(std::nan(""));
    h.add(0.3);
    EXPECT_EQ(h.underflow(), 2.0);
    EXPECT_EQ(h.overflow(), 1.0);
    EXPECT_EQ(h.count(1), 1.0);
    EXPECT_DOUBLE_EQ(h.density(1), 1.0 / (4.0 * 0.25));
}

TEST(Histogram, LogBinsRecoverPowerLawDensity) {
    // x = u^(-1) with u uniform on (0, 1] has density x^-2 on [1, inf).
    Histogram h(1.0, 100.0, 20, Histogram::Scale::Log);
    const int n = 200000;
    for (int k = 0; k < n; ++k) h.add(1.0 / ((k + 0.5) / n));
    for (std::size_t b = 0; b < h.size(); ++b) {
        const double exact = (1.0 / h.edge(b) - 1.0 / h.edge(b + 1)) / h.width(b);  // bin average of x^-2
        EXPECT_NEAR(h.density(b) / exact, 1.0, 1e-3) << "bin " << b;
    }
}

TEST(Moments, GaussianHasZeroSonineCoefficient) {
    std::mt19937_64 rng(7);
    std::normal_distribution<double> g(0.0, 2.0);
    Moments m;
    for (int k = 0; k < 400000; ++k) m.add(g(rng));
    EXPECT_NEAR(m.raw(2), 4.0, 0.03);
    EXPECT_NEAR(m.kurtosis(), 3.0, 0.03);
    EXPECT_NEAR(m.sonine_a2(), 0.0, 0.01);
}

TEST(Moments, TwoPointDistributionHasKnownKurtosis) {
    // x = +-1 with equal weight: <x^2> = <x^4> = 1, kurtosis 1, a2 = 1/3 - 1.
    Moments m;
    for (int k = 0; k < 10; ++k) m.add(k % 2 ? 1.0 : -1.0);
    EXPECT_DOUBLE_EQ(m.kurtosis(), 1.0);
    EXPECT_DOUBLE_EQ(m.sonine_a2(), 1.0 / 3.0 - 1.0);
    EXPECT_DOUBLE_EQ(m.mean(), 0.0);
}
