#pragma once
// The stages of one `vibrogas run` (app/run/command.hpp) as a resumable computation: the loops'
// positions are values, saved with the World and every accumulator in a checkpoint
// (app/checkpoint/checkpoint_file.hpp) and restored from one, so that a run stopped anywhere and
// resumed does the very computation the uninterrupted run does.

#include <iosfwd>
#include <optional>
#include <string>

#include "app/checkpoint/checkpoint_file.hpp"
#include "app/checkpoint/run_recipe.hpp"
#include "app/run/command.hpp"
#include "app/run_file/run_file.hpp"
#include "app/stop_signal.hpp"

namespace vg::app {

// Runs (or, with checkpointing.resume, continues) `run` into out_dir; see execute_run.
RunOutcome run_steps(const RunFile& run, const std::string& out_dir, std::ostream* progress,
                     bool progress_is_terminal, const std::string& started, const StopSignal& signals,
                     const RunCheckpointing& checkpointing);

}  // namespace vg::app
