#pragma once
// The temperature profile of the low-density hydrodynamics (paper eq. (8), Appendix C (C9)-(C13))
// and its fit to a measured T(y).
//
// With xi in [0, xi_m] the rescaled height (d xi proportional to rho dy, eq. (C7)):
//   T(xi) / T0 = cosh^2(xi - xi_m/2) / cosh^2(xi_m/2)                (C9), rewritten
//   y / L      = (xi + sinh xi cosh(xi_m - xi)) / (xi_m + sinh xi_m)   (C11)/(C13)
// (C9) as printed, [sinh(xi_m - xi) + sinh xi]^2 / sinh^2 xi_m, equals the cosh form above, which
// is what (C12) inverts. y(xi) is increasing (dy/dxi is proportional to T), so T(y) is found by
// solving (C11) for xi. T0 is the boundary temperature; T is smallest, T0 / cosh^2(xi_m/2), at L/2.
//
// The fit: least squares of T_measured(y) against T0 f(y/L; xi_m) over a window of heights, with
// xi_m free and T0 either free or fixed. For each xi_m the best T0 is linear (closed form), so a
// bracketed 1D search over xi_m comes first; Eigen's Levenberg-Marquardt then polishes (T0, xi_m)
// jointly on the residuals themselves (precision close to machine epsilon, not sqrt(epsilon)).

#include <optional>
#include <vector>

namespace vg::obs {

// T / T0 at height y / L for a given xi_m > 0 (eq. (8)); y / L is clamped into [0, 1].
double eq8_temperature_ratio(double y_over_l, double xi_m);

// xi solving (C11) for y / L in [0, 1].
double eq8_xi(double y_over_l, double xi_m);

struct Eq8Fit {
    double xi_m = 0.0;
    double xi_m_error = 0.0;  // from the curvature of chi^2 (with the reduced chi^2 as variance)
    double t0 = 0.0;
    double t0_error = 0.0;
    double rms_residual = 0.0;  // sqrt(mean (T_fit - T)^2) over the fitted points
    double max_abs_residual = 0.0;
    int points = 0;
    bool converged = false;
    std::vector<double> y_over_l, residual;  // per fitted point: T_fit - T
};

// Fits T(y) at the heights y / L (only points with lo <= y/L <= hi and finite T are used). Weights
// 1 / error^2 when errors are given (finite, > 0), else equal. fixed_t0 fixes T0.
Eq8Fit fit_eq8(const std::vector<double>& y_over_l, const std::vector<double>& temperature,
               const std::vector<double>& error, double lo, double hi, std::optional<double> fixed_t0 = {});

}  // namespace vg::obs
