#pragma once
// Two or more run folders, quantity by quantity: every profile column, every distribution column
// and every summary scalar with an error, of each run against the first (the reference).
//
// The rule (README "vibrogas compare"): the tolerance in sigmas is a family-wise level,
// level = P(|N(0,1)| > tolerance) (3 sigma: 0.0027). Each comparison of a quantity gets a p-value
// (statistics.hpp: the Sidak-corrected smallest point p-value, Student-t for block errors). With M
// comparisons counted, the runs differ when some p-value is below sidak_level(level, M) =
// 1 - (1 - level)^(1/M); the chance that runs which differ only by their noise are called different
// is then at most `level`. A comparison whose z values repeat an earlier one's (eta is pi/4 rho;
// the species columns of a one-species gas are the totals) is reported but not counted again.

#include <string>
#include <vector>

#include "app/compare/run_folder.hpp"
#include "app/compare/statistics.hpp"

namespace vg::app::compare {

struct CompareSettings {
    double tolerance_sigmas = 3.0;
    double error_scale = 1.0;  // multiplies every error bar (profiles' block errors run low)
    bool with_chi2 = false;    // p = min(1, 2 min(p_max, p_chi2)) instead of p_max (statistics.hpp)
};

enum class QuantityKind { Profile, Distribution, Scalar };

struct QuantityComparison {
    QuantityKind kind = QuantityKind::Profile;
    std::string file;         // "profiles.csv", "distributions/cx.csv", "summary.json"
    std::string column;       // "T", "P_all", "mid_cell.T"
    std::size_t against = 1;  // index of the run compared with run 0
    Deviation deviation;
    std::string x_name;    // "y" for profiles
    double at = 0.0;       // x (of the reference run) of the largest |z|
    bool counted = true;   // false when it repeats an earlier comparison
    bool differs = false;  // p_value below the per-comparison threshold (and counted)
    std::string name() const { return file + ":" + column; }
};

struct ParameterDifference {
    std::string key;                  // "restitution.alpha"
    std::vector<std::string> values;  // per run, as JSON text ("(absent)" when a run lacks it)
};

struct RunComparison {
    std::vector<std::string> runs;
    CompareSettings settings;
    std::vector<ParameterDifference> parameters;  // output.* left out (where a run was written)
    std::vector<QuantityComparison> quantities;
    std::vector<std::string> not_compared;  // "<file>:<column>: only in ..." and the like
    std::size_t counted = 0;                // M
    double family_level = 0.0;              // level_of_sigmas(tolerance)
    double threshold = 0.0;                 // sidak_level(family_level, M)
    double overall_p = 1.0;                 // sidak(smallest counted p, M)
    bool differ = false;
};

// Throws UsageError for fewer than two runs or tables whose grids do not match (different row
// counts, or x values that differ beyond one common scale factor, e.g. other observables settings).
RunComparison compare_runs(const std::vector<RunFolder>& runs, const CompareSettings& settings);

// The comparisons sorted by p-value (smallest first; ties by the largest |z|).
std::vector<const QuantityComparison*> by_significance(const RunComparison& c);

}  // namespace vg::app::compare
