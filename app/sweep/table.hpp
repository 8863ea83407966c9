#pragma once
// The end of a sweep: one row per point, from its run (one replica) or its merged replicas
// (OUT/<point>/merged/, app/sweep/replica_merge.hpp), written to OUT/sweep.csv.
//
// sweep.csv columns: point (the folder name), one column per --vary key (its value), replicas,
// replicas_ok, seed (of replica 0; replica r has seed + r), status, reason, then every summary
// scalar of app/sweep/summary_scalars.hpp as <name>,<name>_err: a single run's own error (block
// averages) where its summary has one, the replica spread (standard error of the mean over the
// replicas) for a merged point, empty where there is none. Status: "ok"; "partial" (some replicas
// failed: the others are merged, reason says which); "failed", "interrupted", "not_run" (no numbers).
// No timing and no path outside OUT goes in, so the file depends only on the runs' results: a
// threaded and an MPI sweep of the same runs write the same bytes.

#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "app/sweep/plan.hpp"
#include "app/sweep/workers.hpp"

namespace vg::app {

struct PointRow {
    std::string status;
    std::string reason;
    int replicas_ok = 0;
    std::optional<nlohmann::json> summary;  // the run's or the merged one
};

// Merges the replicas of every point that has two or more complete ones (R > 1) and reads the
// summaries: the rows of sweep.csv, in the plan's order.
std::vector<PointRow> finish_points(const SweepPlan& plan, const std::vector<RunResult>& results);

std::string sweep_csv(const SweepPlan& plan, const std::vector<PointRow>& rows);

}  // namespace vg::app
