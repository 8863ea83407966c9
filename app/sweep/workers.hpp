#pragma once
// Runs a sweep's runs on worker threads of this process.
//
// Threads, not processes: a run shares nothing mutable with another. The engine has no globals (one
// World owns its state; its random streams are its own), a run writes only into its own folder
// (temporary names are per file), its progress is off, and the one process-wide variable, the
// stop flag of SIGINT/SIGTERM (app/stop_signal.hpp), is installed once by the sweep and read by every
// run through execute_run's `stop`. So a stop reaches all workers at once: each running run stops
// within a second (app/interruptible_advance.hpp), writes its checkpoint and its averages so far
// marked "complete": false, no new run starts, and the runs already complete are left as they are.
// A sweep started again skips the complete runs and resumes each interrupted one from its checkpoint
// (DIR/checkpoint.vgck, checked against the run's parameters and the build: one that cannot be
// used fails that run with the reason; the user removes it to run from zero).
// A run that fails (an inelastic collapse, ...) is recorded with its reason; the others go on.

#include <string>
#include <vector>

#include "app/stop_signal.hpp"
#include "app/sweep/plan.hpp"
#include "app/sweep/progress.hpp"

namespace vg::app {

enum class RunState { NotRun, Ok, Failed, Interrupted };
const char* to_string(RunState state);  // "not_run", "ok", "failed", "interrupted"

struct RunResult {
    RunState state = RunState::NotRun;
    std::string reason;    // why it failed or stopped
    bool resumed = false;  // continued from its checkpoint
};

// True when run.dir holds this run complete (run.json "complete": true, status "complete", and
// summary.json there). Throws UsageError when the folder's complete run has other parameters
// than the plan's (the run file or a flag changed since): its results would be mixed in silently.
bool already_complete(const SweepRun& run);

// Runs plan.runs[i] for every i of `todo` on `jobs` threads, in that order; results[i] gets each
// outcome (results has one entry per run of the plan). Returns when all are done or, after a stop,
// when the running ones have stopped.
void run_on_threads(const SweepPlan& plan, const std::vector<std::size_t>& todo, int jobs,
                    const StopSignal& stop, SweepProgress& progress, std::vector<RunResult>& results);

}  // namespace vg::app
