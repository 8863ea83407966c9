#pragma once
// The statistics of `vibrogas compare`: differences of two measured series in units of their
// combined standard error, and the tail probabilities that turn them into a verdict.
//
// Design note. A series is a column of values with standard errors: a profile (errors from block
// averages, each estimated from blocks - 1 degrees of freedom), a histogram (Poisson errors, taken
// as exact) or one summary scalar. At point i, z_i = (a_i - b_i) / sqrt(ea_i^2 + eb_i^2), the errors
// first multiplied by an inflation factor (1 by default). An error estimated from few blocks is
// itself noisy, so z_i is Student-t distributed, with the Welch-Satterthwaite degrees of freedom,
// not normal: with 10 blocks, |z| > 3 happens about 1% of the time, not 0.27% (and measured seed
// pairs of short runs show exactly that). Points where either value or error is not finite (an
// empty slice, nan) or where both errors are 0 (both histograms empty there) are skipped, not counted.
//
// Two tests per series, because differences come in two shapes: a local one (a slice at a wall, a
// bin in a tail) shows as one large |z|; a small systematic one (A(y) a little larger everywhere)
// only as many moderate ones.
//   - largest |z|: p_max = 1 - (1 - p_min)^n, the Sidak-corrected smallest point p-value over the
//     n points. Neighbouring slices are positively correlated; Sidak's inequality keeps it valid
//     (conservative) for them.
//   - chi-square: the sum over points of the squared normal scores of equal tail probability (z
//     itself for exact errors). Neighbouring points are correlated (a hot fluctuation spans several
//     slices), which widens the sum's spread: with rho the lag-one correlation of the scores about
//     their mean (clamped to 0..0.9; a constant shift does not raise it), the sum / c is compared
//     with chi-square of n / c degrees of freedom, c = (1 + rho^2) / (1 - rho^2) (Satterthwaite,
//     for correlations rho^|i-j|): p_chi2.
// The series' p-value is p_max. The chi-square is reported beside it and joins the verdict only on
// request (--with-chi2: min(1, 2 min(p_max, p_chi2)), Bonferroni over the two tests): over 20 seed
// pairs of short runs, 15% of the profile columns had p_chi2 < 0.05, because block errors run about
// 10% low even after the Student-t correction (the README's seed spread of 1.3-1.6x the error bar
// says the same); a chi-square over 20-50 slices sees that, the largest |z| hardly does. Use it
// with --error-scale (e.g. 1.3) to catch small systematic shifts. chi2_per_point is the sum over n.

#include <cstddef>
#include <limits>
#include <vector>

namespace vg::app::compare {

inline constexpr double kExactErrors = std::numeric_limits<double>::infinity();

// P(|X| >= |z|) for X ~ Student's t with `dof` degrees of freedom (normal when dof is infinite).
double two_sided_p(double z, double dof);

// P(X >= chi2) for X ~ chi-square with k degrees of freedom.
double chi_square_upper(double chi2, double k);

// Welch-Satterthwaite degrees of freedom of a - b, given the standard errors and the degrees of
// freedom each was estimated with (kExactErrors: known exactly).
double welch_dof(double ea, double dof_a, double eb, double dof_b);

// 1 - (1 - p)^m: the chance that the smallest of m independent p-values is at most p (Sidak).
double sidak(double p, double m);
// The per-test level that keeps the family-wise level `family_level` over m tests (inverse of sidak).
double sidak_level(double family_level, double m);

// The two-sided normal tail of `sigmas`: 3 sigma -> 0.0027.
double level_of_sigmas(double sigmas);

struct Series {
    std::vector<double> value, error;  // same length
    double error_dof = kExactErrors;   // degrees of freedom of each error (blocks - 1)
};

struct Deviation {
    std::vector<double> z;     // per point; nan where skipped
    std::size_t compared = 0;  // points with a z
    std::size_t largest = 0;   // index of the largest |z| (when compared > 0)
    double max_abs_z = 0.0;
    double chi2_per_point = 0.0;         // sum of squared scores / compared
    double neighbour_correlation = 0.0;  // rho of the chi-square's correction
    double p_chi2 = 1.0;                 // chi-square tail of the sum of scores, `compared` dof
    double p_max = 1.0;                  // sidak(smallest point p, compared)
    double p_value = 1.0;                // p_max (compare_runs may combine it with p_chi2)
};

inline constexpr double kMaxNeighbourCorrelation = 0.9;
// The lag-one autocorrelation of `s` about its mean, clamped to 0..kMaxNeighbourCorrelation (0 for
// fewer than 3 points).
double lag_one_correlation(const std::vector<double>& s);

// a and b must have the same length (std::invalid_argument otherwise). error_scale >= 1 inflates
// both errors. Two different values with zero errors give z = +-inf; equal ones are skipped.
Deviation deviation(const Series& a, const Series& b, double error_scale = 1.0);

}  // namespace vg::app::compare
