#include "app/compare/statistics.hpp"

#include <unsupported/Eigen/SpecialFunctions>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace vg::app::compare {
namespace {

// Eigen's special functions work on arrays; one element each here.
double betainc(double a, double b, double x) {
    Eigen::ArrayXd aa(1), bb(1), xx(1);
    aa << a;
    bb << b;
    xx << x;
    return Eigen::betainc(aa, bb, xx)(0);
}

double igammac(double a, double x) {
    Eigen::ArrayXd aa(1), xx(1);
    aa << a;
    xx << x;
    return Eigen::igammac(aa, xx)(0);
}

// The normal quantile with upper tail q.
double normal_upper_quantile(double q) {
    Eigen::ArrayXd qq(1);
    qq << q;
    return -Eigen::ndtri(qq)(0);
}

}  // namespace

double lag_one_correlation(const std::vector<double>& s) {
    if (s.size() < 3) return 0.0;
    double mean = 0.0;
    for (double v : s) mean += v;
    mean /= static_cast<double>(s.size());
    double num = 0.0, den = 0.0;
    for (std::size_t i = 0; i < s.size(); ++i) {
        den += (s[i] - mean) * (s[i] - mean);
        if (i + 1 < s.size()) num += (s[i] - mean) * (s[i + 1] - mean);
    }
    if (!(den > 0) || !std::isfinite(num / den)) return 0.0;
    return std::clamp(num / den, 0.0, kMaxNeighbourCorrelation);
}

double two_sided_p(double z, double dof) {
    const double t = std::fabs(z);
    if (std::isnan(t)) return 1.0;
    if (std::isinf(t)) return 0.0;
    if (std::isinf(dof) || dof > 1e7) return std::erfc(t / std::sqrt(2.0));
    // P(|T| >= t) = I_{dof / (dof + t^2)}(dof / 2, 1 / 2), the regularised incomplete beta function.
    return betainc(0.5 * dof, 0.5, dof / (dof + t * t));
}

double chi_square_upper(double chi2, double k) {
    if (!(k > 0)) return 1.0;
    if (std::isinf(chi2)) return 0.0;
    return igammac(0.5 * k, 0.5 * chi2);
}

double welch_dof(double ea, double dof_a, double eb, double dof_b) {
    const double va = ea * ea, vb = eb * eb;
    const double denom =
        (std::isinf(dof_a) ? 0.0 : va * va / dof_a) + (std::isinf(dof_b) ? 0.0 : vb * vb / dof_b);
    if (!(denom > 0)) return kExactErrors;
    return (va + vb) * (va + vb) / denom;
}

double sidak(double p, double m) {
    if (p >= 1.0) return 1.0;
    return -std::expm1(m * std::log1p(-p));
}

double sidak_level(double family_level, double m) {
    if (!(m > 0)) return family_level;
    return -std::expm1(std::log1p(-family_level) / m);
}

double level_of_sigmas(double sigmas) {
    return std::erfc(sigmas / std::sqrt(2.0));
}

Deviation deviation(const Series& a, const Series& b, double error_scale) {
    const std::size_t n = a.value.size();
    if (a.error.size() != n || b.value.size() != n || b.error.size() != n)
        throw std::invalid_argument("series of different lengths cannot be compared point by point");
    Deviation d;
    d.z.assign(n, std::nan(""));
    double chi2 = 0.0, p_min = 1.0;
    std::vector<double> scores;  // signed, in order along the table
    for (std::size_t i = 0; i < n; ++i) {
        const double va = a.value[i], vb = b.value[i];
        const double ea = a.error[i] * error_scale, eb = b.error[i] * error_scale;
        if (!std::isfinite(va) || !std::isfinite(vb) || !std::isfinite(ea) || !std::isfinite(eb)) continue;
        const double e = std::hypot(ea, eb);
        double z = 0.0, p = 1.0;
        if (e > 0) {
            z = (va - vb) / e;
            p = two_sided_p(z, welch_dof(ea, a.error_dof, eb, b.error_dof));
        } else if (va != vb) {
            z = va > vb ? std::numeric_limits<double>::infinity() : -std::numeric_limits<double>::infinity();
            p = 0.0;
        } else {
            continue;  // equal and exact (both histograms empty here): no information
        }
        d.z[i] = z;
        ++d.compared;
        // The chi-square adds normal scores of equal tail probability: z itself when the errors
        // are exact, a smaller number for a Student-t z (whose tails are heavier).
        const double score = p > 0 ? normal_upper_quantile(0.5 * p) : std::fabs(z);
        chi2 += std::isfinite(score) ? score * score : std::numeric_limits<double>::infinity();
        scores.push_back(std::copysign(std::isfinite(score) ? score : 1e300, z));
        p_min = std::min(p_min, p);
        if (d.compared == 1 || std::fabs(z) > d.max_abs_z) {
            d.max_abs_z = std::fabs(z);
            d.largest = i;
        }
    }
    if (d.compared > 0) {
        const auto k = static_cast<double>(d.compared);
        d.chi2_per_point = chi2 / k;
        d.neighbour_correlation = lag_one_correlation(scores);
        // Satterthwaite: for scores correlated rho^|i-j|, sum s^2 has variance 2 n c with
        // c = (1 + rho^2) / (1 - rho^2); sum / c is then close to chi-square with n / c dof.
        const double r2 = d.neighbour_correlation * d.neighbour_correlation;
        const double c = (1.0 + r2) / (1.0 - r2);
        d.p_chi2 = chi_square_upper(chi2 / c, k / c);
        d.p_max = sidak(p_min, k);
        d.p_value = d.p_max;
    }
    return d;
}

}  // namespace vg::app::compare
