#pragma once
// Tables I and II of the paper: the temperature ratios gamma, gamma_x, gamma_r in the middle of
// the cell (summary.json's mid-cell values, 0.4-0.6 L) against the printed ones, as CSV, markdown,
// an HTML table for the report and one claim per printed number.

#include <string>
#include <vector>

#include "app/reproduce/registry.hpp"

namespace vg::app::reproduce {

// One printed line: the paper's values as printed ("" where the paper leaves the cell blank).
struct PaperRow {
    std::string key;      // mass_ratio ("3") or alpha_11,alpha_12,alpha_22 ("0.9,0.8,0.7")
    std::string alpha_t;  // "-1", "-0.5", "0"
    std::string gamma, gamma_x, gamma_r;
};

struct MeasuredRow {
    double gamma, gamma_err, gamma_x, gamma_x_err, gamma_r, gamma_r_err;
    double error_dof;  // of the errors (replicas - 1)
};

// The table's files and claims. key_header: "mass_ratio" or "alpha_11,alpha_12,alpha_22";
// measured[i] belongs to paper[i].
ItemOutput table_output(const std::string& name, const std::string& title, const std::string& key_header,
                        const std::vector<PaperRow>& paper, const std::vector<MeasuredRow>& measured);

// The two-sided level of a number's comparison with the paper (3 sigma of a normal: 0.0027).
inline constexpr double kPaperLevel = 0.0027;

}  // namespace vg::app::reproduce
