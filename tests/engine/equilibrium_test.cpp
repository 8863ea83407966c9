// Elastic hard disks in a periodic box: conservation laws, relaxation to the Maxwellian, and the
// equilibrium collision rate and pressure against Enskog theory with Henderson's contact value.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "engine/world.hpp"
#include "tests/support/test_worlds.hpp"

namespace {

using vg::testing::henderson_chi;
using vg::testing::periodic_gas;

// <v^4> / <v^2>^2 over all particles of a snapshot.
void accumulate_moments(const vg::Snapshot& s, double& m2, double& m4) {
    for (const auto& v : s.velocity) {
        const double v2 = vg::norm2(v);
        m2 += v2;
        m4 += v2 * v2;
    }
}

}  // namespace

TEST(ElasticEquilibrium, MillionCollisionsConserveEnergyAndMomentumAndRelaxToMaxwellian) {
    auto d = periodic_gas(2000, 0.2, 1.0, 21);
    d.initial.velocities = vg::VelocityStart::FixedSpeed;  // kurtosis 1 at t = 0
    d.engine.validate_every = 100000;
    vg::World w(d);
    const double e0 = w.kinetic_energy();
    double m2 = 0, m4 = 0;
    accumulate_moments(w.snapshot(), m2, m4);
    EXPECT_NEAR(m4 * 2000 / (m2 * m2), 1.0, 0.01);
    w.advance_collisions(200000);  // relaxation: ~200 collisions per disk
    m2 = m4 = 0;
    const double t_start = w.time();
    for (int k = 1; k <= 100; ++k) {
        w.advance_collisions(8000);
        accumulate_moments(w.snapshot(), m2, m4);
    }
    ASSERT_GE(w.counters().collisions, 1000000u);
    ASSERT_GT(w.time(), t_start);
    // Conservation over 10^6 collisions (elastic law, exact free flight).
    EXPECT_NEAR(w.kinetic_energy(), e0, 1e-10 * e0);
    EXPECT_NEAR(w.momentum().x, 0.0, 1e-12);
    EXPECT_NEAR(w.momentum().y, 0.0, 1e-12);
    EXPECT_NO_THROW(w.validate());
    // 2D Maxwellian: v^2 is exponential, so <v^4> / <v^2>^2 = 2.
    const double samples = 100.0 * 2000.0;
    const double kurtosis = (m4 / samples) / ((m2 / samples) * (m2 / samples));
    EXPECT_NEAR(kurtosis, 2.0, 0.02);
    std::printf("relative energy drift %.3e, kurtosis %.4f\n", std::abs(w.kinetic_energy() / e0 - 1.0),
                kurtosis);
}

class EnskogEquilibrium : public ::testing::TestWithParam<double> {};

TEST_P(EnskogEquilibrium, CollisionRateAndVirialPressureMatchHendersonChi) {
    const double eta = GetParam();
    const std::size_t n = 1000;
    vg::World w(periodic_gas(n, eta, 1.0, 31));
    w.advance_collisions(300000);  // melt the start and forget it
    const vg::Counters c0 = w.counters();
    const double t0 = w.time();
    w.advance_collisions(1000000);
    const vg::Counters& c1 = w.counters();
    const double dt = w.time() - t0;
    const double area = w.lx() * w.ly();
    const double rho = static_cast<double>(n) / area;
    const double temperature = w.kinetic_energy() / static_cast<double>(n);  // T = <m v^2> / 2
    const double chi = henderson_chi(eta);
    // Enskog collision frequency per disk, omega = 2 n sigma chi sqrt(pi T / m); each collision
    // involves two disks, so the count rate is N omega / 2.
    const double omega_enskog = 2.0 * rho * chi * std::sqrt(std::numbers::pi * temperature);
    const double omega =
        2.0 * static_cast<double>(c1.collisions - c0.collisions) / (static_cast<double>(n) * dt);
    EXPECT_NEAR(omega / omega_enskog, 1.0, 0.02) << "eta = " << eta;
    // Virial pressure from the collision record: P A = N T + (1/2t) sum r_ij . dp_i, and the
    // hard-disk equation of state Z = P / (rho T) = 1 + 2 eta chi.
    const double pressure = rho * temperature + (c1.virial - c0.virial) / (2.0 * area * dt);
    const double z = pressure / (rho * temperature);
    EXPECT_NEAR(z / (1.0 + 2.0 * eta * chi), 1.0, 0.02) << "eta = " << eta;
    std::printf("eta %.2f: omega/omega_Enskog = %.4f, Z/(1 + 2 eta chi) = %.4f\n", eta, omega / omega_enskog,
                z / (1.0 + 2.0 * eta * chi));
}

INSTANTIATE_TEST_SUITE_P(PackingFractions, EnskogEquilibrium, ::testing::Values(0.1, 0.3, 0.5));
