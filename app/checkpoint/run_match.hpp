#pragma once
// Whether a checkpoint belongs to a run: the run's parameters (without where its files go and how
// progress is shown) must be those the checkpoint was written for.

#include <cstdint>
#include <string>

#include "app/checkpoint/checkpoint_file.hpp"
#include "app/run_file/run_file.hpp"

namespace vg::app {

// The run's parameters as JSON without its output table (folder, progress), plus the trajectory
// interval, and their 64-bit FNV-1a hash: what a checkpoint must match to continue.
std::string run_parameters_json(const RunFile& run);
std::uint64_t run_parameters_hash(const RunFile& run);

// CheckpointError unless the checkpoint was written for `run`'s parameters, naming the first
// difference (`where` names the run the caller holds, e.g. "this sweep's run").
void require_same_parameters(const Checkpoint& c, const RunFile& run, const std::string& name,
                             const std::string& where);

}  // namespace vg::app
