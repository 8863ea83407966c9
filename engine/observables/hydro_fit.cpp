#include "engine/observables/hydro_fit.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <unsupported/Eigen/NonLinearOptimization>

namespace vg::obs {

double eq8_xi(double u, double xi_m) {
    u = std::clamp(u, 0.0, 1.0);
    const double denom = xi_m + std::sinh(xi_m);
    auto y_of = [&](double xi) { return (xi + std::sinh(xi) * std::cosh(xi_m - xi)) / denom; };
    // dy/dxi = 2 cosh^2(xi - xi_m/2) / denom > 0: safeguarded Newton inside a shrinking bracket.
    double lo = 0.0, hi = xi_m, xi = u * xi_m;
    for (int it = 0; it < 200; ++it) {
        const double f = y_of(xi) - u;
        if (f > 0.0)
            hi = xi;
        else
            lo = xi;
        const double c = std::cosh(xi - 0.5 * xi_m);
        const double step = f / (2.0 * c * c / denom);
        double next = xi - step;
        if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
        if (std::abs(next - xi) <= 1e-15 * std::max(1.0, xi_m)) return next;
        xi = next;
    }
    return xi;
}

double eq8_temperature_ratio(double u, double xi_m) {
    const double xi = eq8_xi(u, xi_m);
    const double c = std::cosh(xi - 0.5 * xi_m) / std::cosh(0.5 * xi_m);
    return c * c;
}

namespace {

struct Data {
    std::vector<double> u, t, w;  // heights / L, temperatures, sqrt weights
};

// Best T0 for given xi_m (weighted linear least squares), and the weighted sum of squares.
double profile_t0(const Data& d, double xi_m, std::optional<double> fixed, double& t0) {
    double sff = 0.0, sft = 0.0;
    std::vector<double> f(d.u.size());
    for (std::size_t k = 0; k < d.u.size(); ++k) {
        f[k] = eq8_temperature_ratio(d.u[k], xi_m);
        const double w2 = d.w[k] * d.w[k];
        sff += w2 * f[k] * f[k];
        sft += w2 * f[k] * d.t[k];
    }
    t0 = fixed ? *fixed : sft / sff;
    double ss = 0.0;
    for (std::size_t k = 0; k < d.u.size(); ++k) {
        const double r = d.w[k] * (t0 * f[k] - d.t[k]);
        ss += r * r;
    }
    return ss;
}

// Residual functor for Eigen's Levenberg-Marquardt: x = (xi_m, T0) or (xi_m) when T0 is fixed.
// (The functor interface Eigen's NonLinearOptimization and NumericalDiff modules expect.)
struct Residuals {
    using Scalar = double;
    using InputType = Eigen::VectorXd;
    using ValueType = Eigen::VectorXd;
    using JacobianType = Eigen::MatrixXd;
    enum { InputsAtCompileTime = Eigen::Dynamic, ValuesAtCompileTime = Eigen::Dynamic };
    const Data* d;
    std::optional<double> fixed;
    Residuals(const Data& data, std::optional<double> f) : d(&data), fixed(f) {}
    int inputs() const { return fixed ? 1 : 2; }
    int values() const { return static_cast<int>(d->u.size()); }
    int operator()(const Eigen::VectorXd& x, Eigen::VectorXd& r) const {
        const double xi_m = std::abs(x(0));
        const double t0 = fixed ? *fixed : x(1);
        for (std::size_t k = 0; k < d->u.size(); ++k) {
            r(static_cast<Eigen::Index>(k)) = d->w[k] * (t0 * eq8_temperature_ratio(d->u[k], xi_m) - d->t[k]);
        }
        return 0;
    }
};

// The points inside [lo, hi] with a finite temperature (and, when weighted, a positive finite error).
Data select_points(const std::vector<double>& y_over_l, const std::vector<double>& temperature,
                   const std::vector<double>& error, double lo, double hi) {
    Data d;
    const bool weighted = !error.empty();
    for (std::size_t k = 0; k < y_over_l.size(); ++k) {
        if (y_over_l[k] < lo || y_over_l[k] > hi || !std::isfinite(temperature[k])) continue;
        double w = 1.0;
        if (weighted) {
            if (!(std::isfinite(error[k]) && error[k] > 0.0)) continue;
            w = 1.0 / error[k];
        }
        d.u.push_back(y_over_l[k]);
        d.t.push_back(temperature[k]);
        d.w.push_back(w);
    }
    return d;
}

// Stage 1 of the fit: xi_m from a scan on a log grid, then a golden-section search around the best
// grid point (T0 profiled out at each xi_m).
double search_xi_m(const Data& d, std::optional<double> fixed_t0) {
    auto ss_of = [&](double xi_m) {
        double t0 = 0.0;
        return profile_t0(d, xi_m, fixed_t0, t0);
    };
    double best = 1e-3, best_ss = ss_of(best);
    const int grid = 120;
    for (int k = 1; k <= grid; ++k) {
        const double xi = 1e-3 * std::pow(1e5, static_cast<double>(k) / grid);  // 1e-3 .. 100
        const double s = ss_of(xi);
        if (s < best_ss) {
            best_ss = s;
            best = xi;
        }
    }
    double a = best / std::pow(1e5, 1.0 / grid), b = best * std::pow(1e5, 1.0 / grid);
    const double gr = 0.5 * (std::sqrt(5.0) - 1.0);
    double c = b - gr * (b - a), e = a + gr * (b - a);
    double fc = ss_of(c), fe = ss_of(e);
    for (int it = 0; it < 200 && (b - a) > 1e-12 * b; ++it) {
        if (fc < fe) {
            b = e;
            e = c;
            fe = fc;
            c = b - gr * (b - a);
            fc = ss_of(c);
        } else {
            a = c;
            c = e;
            fc = fe;
            e = a + gr * (b - a);
            fe = ss_of(e);
        }
    }
    return 0.5 * (a + b);
}

}  // namespace

Eq8Fit fit_eq8(const std::vector<double>& y_over_l, const std::vector<double>& temperature,
               const std::vector<double>& error, double lo, double hi, std::optional<double> fixed_t0) {
    Eq8Fit fit;
    const Data d = select_points(y_over_l, temperature, error, lo, hi);
    const bool weighted = !error.empty();
    fit.points = static_cast<int>(d.u.size());
    const int nparam = fixed_t0 ? 1 : 2;
    if (fit.points < nparam + 1) {  // nothing fitted: every number of the fit is unknown, none is 0
        constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
        fit.xi_m = fit.t0 = fit.xi_m_error = fit.t0_error = fit.rms_residual = fit.max_abs_residual = kNaN;
        return fit;
    }

    // 1) xi_m by a grid scan and a golden-section search.
    double xi_m = search_xi_m(d, fixed_t0);
    double t0 = 0.0;
    profile_t0(d, xi_m, fixed_t0, t0);

    // 2) Levenberg-Marquardt on the residuals (numerical Jacobian).
    Residuals functor(d, fixed_t0);
    Eigen::NumericalDiff<Residuals> numdiff(functor);
    Eigen::LevenbergMarquardt<Eigen::NumericalDiff<Residuals>> lm(numdiff);
    lm.parameters.xtol = 1e-15;
    lm.parameters.ftol = 1e-15;
    lm.parameters.maxfev = 2000;
    Eigen::VectorXd x(nparam);
    x(0) = xi_m;
    if (!fixed_t0) x(1) = t0;
    const auto status = lm.minimize(x);
    fit.converged = status != Eigen::LevenbergMarquardtSpace::ImproperInputParameters;
    // Keep the polished values only if they do not make things worse.
    Eigen::VectorXd r(fit.points), r0(fit.points);
    Eigen::VectorXd x0(nparam);
    x0(0) = xi_m;
    if (!fixed_t0) x0(1) = t0;
    functor(x, r);
    functor(x0, r0);
    if (r.squaredNorm() <= r0.squaredNorm()) {
        xi_m = std::abs(x(0));
        if (!fixed_t0) t0 = x(1);
    } else {
        x = x0;
        r = r0;
    }
    fit.xi_m = xi_m;
    fit.t0 = fixed_t0 ? *fixed_t0 : t0;

    // 3) Errors from J^T J at the optimum, scaled by the reduced chi^2 (unweighted or weighted).
    Eigen::MatrixXd jac(fit.points, nparam);
    numdiff.df(x, jac);
    const Eigen::MatrixXd jtj = jac.transpose() * jac;
    const double dof = std::max(1, fit.points - nparam);
    const double s2 = r.squaredNorm() / dof;
    const Eigen::MatrixXd cov = jtj.inverse() * (weighted ? std::max(1.0, s2) : s2);
    fit.xi_m_error = std::sqrt(std::abs(cov(0, 0)));
    fit.t0_error = fixed_t0 ? 0.0 : std::sqrt(std::abs(cov(1, 1)));

    double sum2 = 0.0;
    for (std::size_t k = 0; k < d.u.size(); ++k) {
        const double res = fit.t0 * eq8_temperature_ratio(d.u[k], fit.xi_m) - d.t[k];
        fit.y_over_l.push_back(d.u[k]);
        fit.residual.push_back(res);
        sum2 += res * res;
        fit.max_abs_residual = std::max(fit.max_abs_residual, std::abs(res));
    }
    fit.rms_residual = std::sqrt(sum2 / static_cast<double>(d.u.size()));
    return fit;
}

}  // namespace vg::obs
