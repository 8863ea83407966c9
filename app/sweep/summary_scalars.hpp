#pragma once
// The scalars of a summary.json, flattened: one name per number, with its error where the summary
// gives one. This is what sweep.csv puts in columns and what the replica merge averages.
//   {"mid_cell": {"T": {"value": v, "error": e}}}  ->  mid_cell.T = v, error e
//   {"eq8_fit": {"xi_m": v, "xi_m_error": e}}       ->  eq8_fit.xi_m = v, error e
//   {"alpha1d": {"collisions": n}}                  ->  alpha1d.collisions = n, error from
//                                                      "replica_spread" (a merged summary) or none
// Arrays (ranges, fit residuals), booleans and strings are not scalars; null is a NaN value.

#include <limits>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace vg::app {

struct SummaryScalar {
    std::string name;  // dotted path, e.g. "mid_cell.T"
    double value = std::numeric_limits<double>::quiet_NaN();
    double error = std::numeric_limits<double>::quiet_NaN();
    std::string value_at;  // JSON pointers into the summary ("/mid_cell/T/value")
    std::string error_at;  // empty when the summary holds no error for it
};

std::vector<SummaryScalar> summary_scalars(const nlohmann::json& summary);

}  // namespace vg::app
