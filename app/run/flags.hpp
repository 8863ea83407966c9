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

namespace CLI {
class App;
}

namespace vg::app {

struct RunOptions {
    std::string run_file;
    std::string out;                // empty = [output] dir of the run file
    std::vector<std::string> sets;  // --set key=value, in order
    std::optional<std::uint64_t> seed;
    std::optional<std::size_t> n;
    std::optional<double> eta0, alpha, average_time;
    std::optional<int> bins;
};

// Adds --seed, --n, --eta0 and --alpha (into `options`) to a command: `run` and `render` take them
// with the same checks, help and precedence (flags first, then --set).
void add_world_flags(CLI::App& command, RunOptions& options);

// The flags as run-file assignments (LoadOptions::flags, n_total), for load_run_file; `vibrogas
// render` takes the same ones.
LoadOptions flag_load_options(const RunOptions& options);

// The run file with the flags applied (flags first, then --set, so --set has the last word).
RunFile load_with_flags(const RunOptions& options);

}  // namespace vg::app
