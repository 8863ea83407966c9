// The steady-state detector (engine/observables/steady_state.hpp) on windows made up to show each
// rule: a trend beyond the windows' own fluctuations, too few collisions per disk, the energy
// balance (a cooling gas never balances), a runaway.
#include <gtest/gtest.h>

#include <cmath>

#include "engine/observables/steady_state.hpp"
#include "engine/rng.hpp"

using namespace vg::obs;

namespace {

// A window of mean energy e, balanced (given = lost = 10, exchange 10), with c collisions per disk.
EnergyWindow balanced(double t, double e, double c = 50.0) {
    return {t, e, 10.0, 10.0, 10.0, c};
}

}  // namespace

TEST(BlockError, StandardErrorOfTheMeanFromSubBlockMeans) {
    // Blocks of 2: means 1, 3, 5, 7 -> SE = sqrt(sum (m - 4)^2 / (4 * 3)) = sqrt(20 / 12).
    EXPECT_NEAR(block_error({0, 2, 2, 4, 4, 6, 6, 8}, 4), std::sqrt(20.0 / 12.0), 1e-12);
    EXPECT_EQ(block_error({1.0, 2.0}, 8), 0.0);  // too few samples: unknown, not small
}

TEST(SteadyState, AStationaryBalancedGasIsSteadyADriftingOneIsNot) {
    SteadyStateDetector d(3, 0.05, 10.0);
    double e = 100.0;
    for (int k = 0; k < 6; ++k) {  // relaxing: 20% less per window, no noise
        EXPECT_FALSE(d.add(balanced(k, e)));
        e *= 0.8;
    }
    EXPECT_NE(d.reason().find("fall"), std::string::npos) << d.reason();
    for (int k = 6; k < 9; ++k) d.add(balanced(k, e * (k % 2 ? 1.01 : 0.99)));
    EXPECT_FALSE(d.steady()) << "the last 4 windows still hold a relaxing one";
    EXPECT_TRUE(d.add(balanced(9, e)));
    EXPECT_EQ(d.reason(), "");
}

// The class of fault behind thermal_walls.toml never being steady: window energies that fluctuate
// by 10% with no trend are stationary; the fixed 5% tolerance alone refused them for ever.
TEST(SteadyState, FluctuationsWithoutATrendAreStationaryWhateverTheirSize) {
    vg::Rng rng(7);
    int steady = 0, tested = 0;
    for (int trial = 0; trial < 200; ++trial) {
        SteadyStateDetector d(3, 0.05, 10.0);
        for (int k = 0; k < 4; ++k) {
            EnergyWindow w = balanced(k, 100.0 * (1.0 + 0.1 * rng.normal()));
            w.energy_error = 10.0;  // the windows' own standard error: the 10% they fluctuate by
            d.add(w);
        }
        ++tested;
        steady += d.steady();
    }
    // Three steps, each within 3 sigma (of sqrt(2) x 10) with probability 0.9973, and the span too.
    EXPECT_GT(steady, tested * 95 / 100) << steady << " of " << tested;
}

TEST(SteadyState, ACoolingGasIsNeverSteady) {
    // Free cooling (Haff's law, E ~ 1 / (1 + t / t0)^2): energy is lost, none put in. Even late,
    // when the fall per window is within the tolerance, it never balances.
    SteadyStateDetector d(3, 0.05, 10.0);
    for (int k = 0; k < 200; ++k) {
        const double t = 1000.0 * k;
        const double e = 100.0 / std::pow(1.0 + t / 10.0, 2.0);
        EXPECT_FALSE(d.add({t, e, 0.0, 0.1 * e, 0.0, 50.0})) << "window " << k;
    }
    EXPECT_NE(d.reason().find("cooling"), std::string::npos) << d.reason();
    EXPECT_TRUE(std::isinf(energy_balance(0.0, 1.0, 0.0)));
    EXPECT_TRUE(std::isnan(energy_balance(0.0, 0.0, 0.0)));  // elastic gas, elastic walls
}

TEST(SteadyState, WindowsWithTooFewCollisionsPerDiskAreNeverSteady) {
    SteadyStateDetector d(3, 0.05, 10.0);
    for (int k = 0; k < 20; ++k) EXPECT_FALSE(d.add(balanced(k, 100.0, 1.0)));  // 1 collision per disk
    EXPECT_NE(d.reason().find("collisions per disk"), std::string::npos) << d.reason();
    // The same windows with enough collisions are steady.
    SteadyStateDetector ok(3, 0.05, 10.0);
    for (int k = 0; k < 4; ++k) ok.add(balanced(k, 100.0, 10.0));
    EXPECT_TRUE(ok.steady());
}

TEST(SteadyState, ARunawayIsFlagged) {
    SteadyStateDetector d(3, 0.05, 10.0);
    vg::Rng rng(3);
    double e = 1.0;
    for (int k = 0; k < 10; ++k) {
        d.add({static_cast<double>(k), e * (1.0 + 0.05 * rng.normal()), 10.0, 8.0, 10.0, 50.0});
        e *= 1.5;
    }
    EXPECT_TRUE(d.runaway());
    EXPECT_FALSE(d.steady());
    SteadyStateDetector calm(3, 0.05, 10.0);
    for (int k = 0; k < 10; ++k) calm.add(balanced(k, 100.0));
    EXPECT_FALSE(calm.runaway());
}

TEST(SteadyState, ThermalWallsWithAnElasticGasBalanceAgainstTheGrossExchange) {
    // A thermal wall gives and takes: net injection is noise around zero, gross exchange is not.
    SteadyStateDetector d(3, 0.05);
    for (int k = 0; k < 4; ++k) d.add({k + 1.0, 100.0, (k % 2 ? 0.3 : -0.3), 0.0, 400.0});
    EXPECT_TRUE(d.steady());
    EXPECT_NEAR(energy_balance(-0.3, 0.0, 400.0), -0.3 / 400.0, 1e-15);
    EXPECT_NEAR(energy_balance(10.0, 12.0, 10.0), -0.2, 1e-15);  // a sawtooth wall only gives
}
