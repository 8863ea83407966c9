// Free cooling (no driving, periodic box): Haff's law for smooth disks and the rotational to
// translational temperature plateau for rough disks.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "engine/world.hpp"
#include "tests/support/test_worlds.hpp"

namespace {

using vg::testing::henderson_chi;
using vg::testing::periodic_gas;

vg::WorldDef cooling_gas(std::size_t n, double eta, double alpha, double alpha_t, std::uint64_t seed) {
    vg::WorldDef d = periodic_gas(n, eta, alpha, seed);
    d.alpha_t_all = alpha_t;
    return d;
}

// Translational T = <m v^2>/2 and rotational Tr = <I w^2> (one rotational degree of freedom).
void temperatures(const vg::World& w, double& t, double& tr) {
    const vg::Snapshot s = w.snapshot();
    t = tr = 0;
    for (std::size_t i = 0; i < s.size(); ++i) {
        const auto& sp = s.species[s.species_of[i]];
        t += 0.5 * sp.mass * vg::norm2(s.velocity[i]);
        tr += sp.inertia * s.omega[i] * s.omega[i];
    }
    t /= static_cast<double>(s.size());
    tr /= static_cast<double>(s.size());
}

}  // namespace

TEST(FreeCooling, SmoothDisksFollowHaffsLaw) {
    // Haff (J. Fluid Mech. 134, 401 (1983)) in 2D with Enskog's collision frequency:
    // dT/dt = -(1 - alpha^2) omega(T) T (1 + 3 a2 / 16) / 2, omega = 2 n sigma chi sqrt(pi T / m),
    // so T(t) = T0 / (1 + t / t0)^2 with
    //   1 / t0 = (1 - alpha^2) n sigma chi sqrt(pi T0 / m) (1 + 3 a2 / 16) / 2,
    // where a2 is the cooling state's first Sonine coefficient (van Noije & Ernst, Granular
    // Matter 1, 57 (1998)): a2 = 16 (1 - a)(1 - 2a^2) / (25 + 24 d - a (57 - 8 d) - 2 (1 - a) a^2).
    const double alpha = 0.9, eta = 0.05, d = 2.0;
    const double a2 = 16 * (1 - alpha) * (1 - 2 * alpha * alpha) /
                      (25 + 24 * d - alpha * (57 - 8 * d) - 2 * (1 - alpha) * alpha * alpha);
    // One cooling gas fluctuates by ~2% at t = 2 t0 (the long-wavelength modes of the cooling
    // state grow from random seeds), so the ratio is averaged over independent gases.
    const double fractions[3] = {0.5, 1.0, 2.0};
    double ratio[3] = {0, 0, 0};
    const int gases = 6;
    for (int k = 0; k < gases; ++k) {
        const std::size_t n = 2000;
        vg::World w(cooling_gas(n, eta, alpha, -1.0, 61 + static_cast<std::uint64_t>(k)));
        const double rho = static_cast<double>(n) / (w.lx() * w.ly());
        w.advance_to(2.0);  // let the start (Maxwellian) settle into the cooling state
        double t0, tr;
        temperatures(w, t0, tr);
        const double start = w.time();
        const double inv_t0 = (1.0 - alpha * alpha) * rho * henderson_chi(eta) *
                              std::sqrt(std::numbers::pi * t0) * (1.0 + 3.0 * a2 / 16.0) / 2.0;
        for (int m = 0; m < 3; ++m) {
            w.advance_to(start + fractions[m] / inv_t0);
            double t;
            temperatures(w, t, tr);
            ratio[m] += t * (1.0 + fractions[m]) * (1.0 + fractions[m]) / t0 / gases;
        }
    }
    for (int m = 0; m < 3; ++m) {
        std::printf("t = %.1f t0: T / T_Haff = %.4f (mean of %d gases)\n", fractions[m], ratio[m], gases);
        EXPECT_NEAR(ratio[m], 1.0, 0.03) << "at t = " << fractions[m] << " t0";
    }
}

TEST(FreeCooling, RoughDisksReachTheKineticTheoryRotationalPlateau) {
    // Rough disks (App. A), q = 1/2, kappa = q (1 + alpha_t) / (1 + q). Averaging the energy
    // changes of one collision over molecular chaos with Gaussian velocities and spins (our
    // derivation; the 2D counterpart of Huthmann & Zippelius, PRE 56, R6275 (1997) and Luding et
    // al., PRE 58, 3416 (1998)) gives, for r = Tr / T in the homogeneous cooling state,
    //   (kappa^2 / 2q) r^2 + [-(1 - alpha^2) - kappa + kappa^2/2 + 2 kappa/q - kappa^2/q^2] r
    //   - kappa^2 / q = 0.
    // Check: alpha = alpha_t = 1 gives r = 1 (equipartition).
    const double alpha = 0.9, q = 0.5;
    for (double alpha_t : {0.0, 0.6}) {
        const double k = q * (1.0 + alpha_t) / (1.0 + q);
        const double a = k * k / (2.0 * q);
        const double b = -(1.0 - alpha * alpha) - k + k * k / 2.0 + 2.0 * k / q - k * k / (q * q);
        const double c = -k * k / q;
        const double r_pred = (-b + std::sqrt(b * b - 4.0 * a * c)) / (2.0 * a);
        // Dilute, so that the cooling state stays homogeneous (no clusters, no shear flow that
        // would count as translational temperature) while the ratio sits on its plateau.
        vg::World w(cooling_gas(2000, 0.01, alpha, alpha_t, 62));
        w.advance_collisions(16000);  // 16 collisions per disk: the ratio relaxes within ~10
        double sum = 0;
        for (int k2 = 0; k2 < 20; ++k2) {
            w.advance_collisions(1200);  // up to 40 collisions per disk
            double t, tr;
            temperatures(w, t, tr);
            sum += tr / t;
        }
        const double r = sum / 20;
        std::printf("alpha_t = %.1f: Tr/T = %.4f, kinetic theory %.4f\n", alpha_t, r, r_pred);
        // Molecular chaos with Gaussian spins neglects the velocity-spin correlations of the
        // cooling state (Brilliantov et al., PRL 98, 128001 (2007)); they lower r by ~6% here.
        EXPECT_NEAR(r / r_pred, 1.0, 0.08) << "alpha_t = " << alpha_t;
    }
}
