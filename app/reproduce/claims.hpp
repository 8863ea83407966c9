#pragma once
// The paper's claims as checks on measured data: small pure functions of profiles, histograms and
// scalars with their error bars, each returning a Claim that says what it computed, the rule it
// applied and the numbers it found. The paper's statements are mostly qualitative ("larger at the
// walls", "a plateau in the middle"); each check states the quantity and the threshold it uses for
// them, so a reader can disagree with the rule rather than guess it. Every check can fail: each is
// unit-tested on synthetic data that passes and on data that fails (tests/app/reproduce_claims_test.cpp).
//
// Heights are in units of the box height L (y / L in [0, 1]); errors are standard errors (NaN or a
// point with a non-finite value is left out).

#include <string>
#include <vector>

namespace vg::app::reproduce {

struct Claim {
    std::string statement;  // the paper's claim in words (set by the figure)
    std::string quantity;   // what was computed
    std::string threshold;  // the rule that decides pass or fail
    std::string measured;   // the numbers found
    bool passed = false;
};

// A quantity against height: y / L, values and standard errors (same lengths).
struct Profile {
    std::vector<double> y, value, error;
};

// The weighted mean of the points of `p` with y / L in [lo, hi] (weights 1 / error^2; equal
// weights when an error is missing or 0), with its standard error. NaN when no point is there.
struct MeanError {
    double mean;
    double error;
};
MeanError region_mean(const Profile& p, double lo, double hi);

// `a` > `b` at every height of [lo, hi]: each point's a - b > -sigmas x combined error, and the
// pooled difference over the region above +sigmas x its error (a tie is not an order).
Claim check_above(const Profile& a, const Profile& b, double lo, double hi, double sigmas,
                  const std::string& a_name, const std::string& b_name);

// Larger at the walls than in the middle: the mean over the outer `wall` of each side (y/L < wall,
// y/L > 1 - wall) minus the mean over [mid_lo, mid_hi], in units of its combined error, is above
// `sigmas` (sign = +1), or below -sigmas (sign = -1: smaller at the walls).
Claim check_walls_vs_middle(const Profile& p, double wall, double mid_lo, double mid_hi, double sigmas,
                            int sign, const std::string& name);

// A plateau in the middle: the folded profile (y' = min(y, 1 - y)) over [lo, 0.5] fitted with a
// straight line changes by |slope| (0.5 - lo) across it, which must be below `fraction` of the
// wall-to-middle change |mean(y' < wall) - mean(middle)| (and that change must be nonzero).
Claim check_plateau(const Profile& p, double lo, double wall, double fraction, const std::string& name);

// The spread of residuals beyond their noise: sqrt(max(0, mean(r^2) - mean(e^2))), over the finite
// ones (a profile whose points scatter only by their error bars has 0).
double excess_rms(const std::vector<double>& residual, const std::vector<double>& error);

// Flat across [lo, hi]: the profile pooled into slabs of 0.1 L (weighted means), the excess rms
// (above) of the slabs about their mean, over the mean, is
// below `tolerance`; with flat = false the claim is the opposite (above `tolerance`: not flat).
Claim check_flat(const Profile& p, double lo, double hi, double tolerance, const std::string& name,
                 bool flat = true);

// Less flat than a reference: the relative excess rms of `p` over [lo, hi] exceeds the reference's
// by the factor `factor` (and is above zero).
Claim check_less_flat(const Profile& p, const Profile& reference, double lo, double hi, double factor,
                      const std::string& name, const std::string& reference_name);

// A scalar within a range: lo <= value <= hi (either bound may be +-infinity).
Claim check_between(double value, double lo, double hi, const std::string& name);

// A measured exponent (or any scalar with an error) agreeing with a target: |value - target| <=
// tolerance + sigmas x error.
Claim check_near(double value, double error, double target, double tolerance, double sigmas,
                 const std::string& name);

// Values that agree with each other: every pair within tolerance + sigmas x combined error.
Claim check_all_close(const std::vector<double>& values, const std::vector<double>& errors, double tolerance,
                      double sigmas, const std::vector<std::string>& names);

// Values ordered as given: values[k] < values[k + 1] by more than sigmas x combined error for
// every k (increasing = true), or > (increasing = false).
Claim check_monotonic(const std::vector<double>& values, const std::vector<double>& errors, bool increasing,
                      double sigmas, const std::vector<std::string>& names);

// A measured value against the paper's printed one: z = (value - paper) / sqrt(error^2 +
// rounding^2), with rounding the standard deviation of the paper's last printed digit (a half unit
// of it, uniform: unit / sqrt(12)); passes when the two-sided p-value of z under Student's t with
// `dof` degrees of freedom is at least `level`.
struct PaperComparison {
    double difference, combined_error, z, p_value;
    bool passed;
};
PaperComparison compare_with_paper(double value, double error, double dof, double paper, int paper_decimals,
                                   double level);

// The dip between the two highest peaks of a histogram (smoothed by a 3-bin moving average; the
// second peak is the highest point at least `separation` away in x from the first that is a local
// maximum): the lowest value between them over the lower peak. 1 for a histogram with one peak.
double dip_ratio(const std::vector<double>& x, const std::vector<double>& y, double separation);

// The sum of y over the bins with lo <= |x| <= hi, and its error (errors in quadrature).
MeanError band_sum(const std::vector<double>& x, const std::vector<double>& y, const std::vector<double>& e,
                   double lo, double hi);

// Mean and standard deviation of a histogram (densities y at bin centres x).
MeanError histogram_mean_std(const std::vector<double>& x, const std::vector<double>& y);

// Least squares of ln y against x over the points with x in [lo, hi], y > 0 and a relative error
// below max_rel_error (weights 1 / (relative error)^2): slope, intercept and the weighted rms of
// the residuals of ln y. points = 0 when fewer than 3 are usable.
struct LogLinearFit {
    double slope, intercept, rms;
    int points;
};
LogLinearFit fit_log_linear(const std::vector<double>& x, const std::vector<double>& y,
                            const std::vector<double>& e, double lo, double hi, double max_rel_error);

// Decimals printed in the paper's value as written ("0.825" -> 3, "1.0" -> 1).
int decimals_of(const std::string& printed);

// A short number: 4 significant digits.
std::string num(double v);

}  // namespace vg::app::reproduce
