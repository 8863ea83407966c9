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
    bool out_given = false;         // --out appeared (an empty --out "" is refused)
    std::vector<std::string> sets;  // --set key=value, in order
    std::optional<std::uint64_t> seed;
    std::optional<std::size_t> n;
    std::optional<double> eta0, alpha, average_time;
    std::optional<int> bins;
    // Assignments of other commands, applied after the flags above and before --set (sweep's
    // --vary: messages name them as typed, e.g. "--vary restitution.alpha=0.8").
    std::vector<FlagOverride> more_flags;
    std::optional<double> trajectory_every;  // DIR/trajectory.h5, a frame every this simulated time
    std::optional<double> checkpoint_every;  // DIR/checkpoint.vgck every this simulated time
    // The run file's text as read when the run began (a checkpoint's recipe): when set, it is parsed
    // instead of reading run_file, which then only names it (messages, output.dir's default).
    std::optional<std::string> run_file_text;
    std::optional<double> stop_at;  // --stop-at (this session only: not part of a checkpoint's recipe)
};

// The flags above as the run-file assignments they stand for (--alpha 0.8 is restitution.alpha=0.8;
// --n is not one: it scales the composition, LoadOptions::n_total).
std::vector<FlagOverride> flag_overrides(const RunOptions& options);
// Adds --seed, --n, --eta0 and --alpha (into `options`) to a command: `run` and `render` take them
// with the same checks, help and precedence (flags first, then --set).
void add_world_flags(CLI::App& command, RunOptions& options);

// The flags as run-file assignments (LoadOptions::flags, n_total), for load_run_file; `vibrogas
// render` takes the same ones.
LoadOptions flag_load_options(const RunOptions& options);

// The run file with the flags applied (flags first, then --set, so --set has the last word).
// options.run_file is a path, or a preset's name (app/preset_search.hpp).
RunFile load_with_flags(const RunOptions& options);

// The flags of `vibrogas run` that stand for run-file keys (--set, --seed, --n, --eta0, --alpha,
// --average-time, --bins), added to `sub` (run and sweep share them).
void add_run_file_flags(CLI::App* sub, RunOptions& options);

}  // namespace vg::app
