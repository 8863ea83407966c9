#pragma once
// The options of `vibrogas run` and the run file they give: each flag stands for run-file keys
// (--alpha for restitution.alpha, ...), applied before --set; then the run-control times are
// checked against the length of the run.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "app/run_file/run_file.hpp"

namespace vg::app {

struct RunOptions {
    std::string run_file;
    std::string out;                // empty = [output] dir of the run file
    bool out_given = false;         // --out appeared (an empty --out "" is refused)
    std::vector<std::string> sets;  // --set key=value, in order
    std::optional<std::uint64_t> seed;
    std::optional<std::size_t> n;
    std::optional<double> eta0, alpha, average_time;
    std::optional<int> bins;
};

// The run file with the flags applied (flags first, then --set, so --set has the last word).
RunFile load_with_flags(const RunOptions& options);

}  // namespace vg::app
