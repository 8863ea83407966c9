// Eq. (8) / Appendix C: the profile and its fit.
#include <gtest/gtest.h>

#include <cmath>

#include "engine/observables/hydro_fit.hpp"

using namespace vg::obs;

TEST(HydroFit, ProfileSatisfiesC9AndC11) {
    // (C9) as printed: T / T0 = [sinh(xi_m - xi) + sinh xi]^2 / sinh^2 xi_m at the xi of (C11).
    const double xi_m = 2.7;
    for (double u : {0.0, 0.1, 0.3, 0.5, 0.77, 1.0}) {
        const double xi = eq8_xi(u, xi_m);
        const double y = (xi + std::sinh(xi) * std::cosh(xi_m - xi)) / (xi_m + std::sinh(xi_m));
        EXPECT_NEAR(y, u, 1e-14);
        const double c9 = std::pow((std::sinh(xi_m - xi) + std::sinh(xi)) / std::sinh(xi_m), 2);
        EXPECT_NEAR(eq8_temperature_ratio(u, xi_m), c9, 1e-13);
    }
    EXPECT_NEAR(eq8_temperature_ratio(0.0, xi_m), 1.0, 1e-14);
    EXPECT_NEAR(eq8_temperature_ratio(0.5, xi_m), 1.0 / std::pow(std::cosh(xi_m / 2), 2), 1e-14);
    EXPECT_NEAR(eq8_temperature_ratio(0.2, xi_m), eq8_temperature_ratio(0.8, xi_m), 1e-14);  // symmetry
}

TEST(HydroFit, RecoversXiMFromProfileGeneratedByEq8) {
    for (double xi_true : {0.5, 2.0, 4.5}) {
        std::vector<double> u, t;
        for (int k = 0; k < 50; ++k) {
            u.push_back((k + 0.5) / 50.0);
            t.push_back(0.37 * eq8_temperature_ratio(u.back(), xi_true));
        }
        const Eq8Fit fit = fit_eq8(u, t, {}, 0.5, 0.8);
        EXPECT_NEAR(fit.xi_m, xi_true, 1e-6) << "xi_m = " << xi_true;
        EXPECT_NEAR(fit.t0, 0.37, 1e-6);
        EXPECT_LT(fit.rms_residual, 1e-9);
        EXPECT_EQ(fit.points, 15);
        // T0 fixed: the same xi_m.
        const Eq8Fit fixed = fit_eq8(u, t, {}, 0.5, 0.8, 0.37);
        EXPECT_NEAR(fixed.xi_m, xi_true, 1e-6);
    }
}

TEST(HydroFit, NoisyProfileGivesXiMWithinItsError) {
    std::vector<double> u, t, e;
    unsigned state = 12345;
    for (int k = 0; k < 100; ++k) {
        state = state * 1103515245u + 12345u;
        const double noise = (static_cast<double>((state >> 8) % 2001) / 1000.0 - 1.0) * 0.004;  // +-0.4%
        u.push_back((k + 0.5) / 100.0);
        t.push_back(eq8_temperature_ratio(u.back(), 3.0) * (1.0 + noise));
        e.push_back(0.0023 * t.back());
    }
    const Eq8Fit fit = fit_eq8(u, t, e, 0.5, 0.8);
    EXPECT_GT(fit.xi_m_error, 0.0);
    EXPECT_LT(std::abs(fit.xi_m - 3.0), 4.0 * fit.xi_m_error);
}

// Too few points to fit (one slice, or a run stopped early): every number of the fit is unknown.
// Its errors and residuals were reported as 0.0 beside a null xi_m, a fit that looked exact.
TEST(HydroFit, TooFewPointsGiveNoNumbersNotZeros) {
    const Eq8Fit fit = fit_eq8({0.5}, {1.0}, {0.01}, 0.0, 1.0);
    EXPECT_EQ(fit.points, 1);
    for (double v : {fit.xi_m, fit.xi_m_error, fit.t0, fit.t0_error, fit.rms_residual, fit.max_abs_residual})
        EXPECT_TRUE(std::isnan(v));
}
