#pragma once
// A run folder as `vibrogas compare` reads it (README "Files a run writes"): run.json's parameters
// and block count, profiles.csv and distributions/*.csv as tables of columns with their `_err`
// columns, and every summary.json scalar that has an error.

#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace vg::app::compare {

struct Column {
    std::string name;
    std::vector<double> value, error;
};

struct Table {
    std::string file;    // relative to the run folder: "profiles.csv", "distributions/cx.csv"
    std::string x_name;  // the first column: "y", "c_x", ...
    std::vector<double> x;
    std::vector<Column> columns;  // the columns that have an `_err` column, in file order
};

struct Scalar {
    std::string name;  // JSON path in summary.json: "mid_cell.T", "eq8_fit.xi_m"
    double value = 0.0, error = 0.0;
};

struct RunFolder {
    std::filesystem::path path;
    nlohmann::json parameters;  // run.json "parameters"
    int blocks = 0;             // run.json averaging.blocks: the profiles' errors have blocks - 1 dof
    std::vector<Table> tables;  // profiles.csv first, then distributions/ in name order
    std::vector<Scalar> scalars;
};

// Whether `path` looks like a run folder (a folder holding run.json).
bool is_run_folder(const std::filesystem::path& path);

// Reads a run folder. Throws UsageError naming the folder and the file when it is not a run folder,
// a file is missing or a table or JSON file cannot be read.
RunFolder read_run_folder(const std::filesystem::path& path);

// A CSV table as the run writes it: '#' lines, a header row, rows of numbers ("nan" allowed).
// Throws UsageError naming `where` on malformed text.
Table parse_table(const std::string& text, const std::string& file, const std::string& where);

// Every {"value": v, "error": e} object and every "<x>" beside "<x>_error" in summary.json, by path.
std::vector<Scalar> summary_scalars(const nlohmann::json& summary);

}  // namespace vg::app::compare
