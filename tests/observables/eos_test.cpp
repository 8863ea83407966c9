// Equations of state of section II / IV.A: the general eq. (4) against its special cases.
#include <gtest/gtest.h>

#include <numbers>

#include "engine/observables/eos.hpp"

using namespace vg::obs;

TEST(Eos, HendersonChiLowDensityLimitIsOne) {
    EXPECT_DOUBLE_EQ(henderson_chi(0.0), 1.0);
    // Second virial coefficient of hard disks: chi = 1 + (25/16) eta + O(eta^2).
    const double e = 1e-5;
    EXPECT_NEAR((henderson_chi(e) - 1.0) / e, 25.0 / 16.0, 1e-4);
}

TEST(Eos, Eq4ReducesToEq7ForOneSpecies) {
    const double rho = 0.05, T = 0.7, alpha = 0.9, sigma = 1.3;
    const double eta = std::numbers::pi / 4.0 * rho * sigma * sigma;
    const std::vector<SpeciesState> s{{rho, T, 2.0, sigma}};
    EXPECT_NEAR(pressure_eq4(s, {alpha}, ContactValue::JenkinsMancini),
                pressure_eq7(rho, T, alpha, eta, henderson_chi(eta)), 1e-14);
    EXPECT_NEAR(pressure_eq4(s, {alpha}, ContactValue::One), pressure_eq7(rho, T, alpha, eta, 1.0), 1e-14);
}

TEST(Eos, Eq4OfTwoIdenticalSpeciesEqualsOneSpecies) {
    // Splitting a gas into two labelled halves changes nothing (equal mass, size, T, alpha).
    const double rho = 0.08, T = 1.2, a = 0.8;
    const std::vector<SpeciesState> one{{rho, T, 1.0, 1.0}};
    const std::vector<SpeciesState> two{{0.3 * rho, T, 1.0, 1.0}, {0.7 * rho, T, 1.0, 1.0}};
    EXPECT_NEAR(pressure_eq4(two, {a, a, a, a}, ContactValue::JenkinsMancini),
                pressure_eq4(one, {a}, ContactValue::JenkinsMancini), 1e-14);
}

TEST(Eos, Eq11AgreesWithEq4AtChiOneForEqualMasses) {
    const SpeciesState s1{0.03, 1.1, 1.0, 1.0}, s2{0.02, 0.8, 1.0, 1.0};
    const double a11 = 0.9, a12 = 0.8, a22 = 0.7;
    EXPECT_NEAR(pressure_eq11(s1, s2, a11, a12, a22),
                pressure_eq4({s1, s2}, {a11, a12, a12, a22}, ContactValue::One), 1e-14);
}

TEST(Eos, Eq11CrossTermMatchesEq4ForUnequalMasses) {
    // With only unlike collisions (a11 = a22 = -1 removes the like terms), eq. (11) as printed and
    // eq. (4) agree for any mass ratio; the printed like-species terms differ (see eos.hpp).
    const SpeciesState s1{0.03, 1.1, 3.0, 1.0}, s2{0.02, 0.8, 1.0, 1.0};
    EXPECT_NEAR(pressure_eq11(s1, s2, -1.0, 0.8, -1.0),
                pressure_eq4({s1, s2}, {-1.0, 0.8, 0.8, -1.0}, ContactValue::One), 1e-14);
}
