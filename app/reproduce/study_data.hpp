#pragma once
// What a figure is drawn from: the runs of its studies read back from DIR/runs/, one PointData per
// sweep point (the merged replicas, or the one run), with its tables and summary. Figures and
// tables take these as values, so the tests build them from synthetic data.

#include <filesystem>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "app/reproduce/claims.hpp"
#include "app/sweep/result_table.hpp"

namespace vg::app::reproduce {

struct PointData {
    std::vector<std::pair<std::string, std::string>> values;  // the point's --vary values
    std::string folder;                                       // "key=value,..." or "base"
    std::string status = "ok";                                // sweep.csv's: ok, partial, failed, ...
    int replicas = 1;                                         // merged into the numbers
    double ly = 1.0;                                          // box height (profiles' y / ly = y / L)
    double eta0 = 0.0;                                        // the actual mean packing fraction
    double error_dof = 9.0;  // degrees of freedom of the errors: replicas - 1, or blocks - 1
    std::map<std::string, ResultTable> tables;  // "profiles.csv", "distributions/cx.csv", ...
    nlohmann::json summary;
};

struct StudyData {
    std::string name;
    std::vector<PointData> points;  // in the sweep's order
};

using Inputs = std::map<std::string, StudyData>;

// The study's data, or a std::runtime_error naming what is missing (a figure drawn without it).
const StudyData& study(const Inputs& inputs, const std::string& name);
// A point's table, or nullptr.
const ResultTable* table(const PointData& p, const std::string& file);
// A column of a table, or nullptr.
const obs::Column* column(const ResultTable& t, const std::string& name);
// profiles.csv's column `name` against y / L (empty when absent).
Profile profile(const PointData& p, const std::string& name);
// summary.json's value and error at a JSON pointer to a {"value", "error"} pair (NaN when absent).
std::pair<double, double> summary_value(const PointData& p, const std::string& pointer);
// The value of the point's --vary key (empty when the point does not vary it).
std::string point_value(const PointData& p, const std::string& key);

// A "# name = value" statistic of a table's comments (P_all.a2, P_all_y0.200-0.300.kurtosis), NaN
// when absent.
double table_stat(const ResultTable& t, const std::string& name);

// Reads a point folder (merged/ or rep0/): profiles.csv, every distributions/*.csv, summary.json,
// and run.json's box height and averaging blocks. Throws std::runtime_error naming the file.
PointData read_point(const std::filesystem::path& dir);

}  // namespace vg::app::reproduce
