#pragma once
// Merging R replicas of one sweep point (same parameters, seeds S..S+R-1) into one result folder
// with the files of a run: profiles.csv, distributions/*.csv, summary.json, run.json.
//
// Every number is the mean over the replicas, and every error is the standard error of that mean
// from the spread between the replicas: s / sqrt(R) with s the sample standard deviation (R - 1).
// Independent seeds make the replicas independent measurements, so this error holds what a single
// run's block errors miss (correlations longer than a block). Cells where a replica has no finite
// value (an empty slice) average the replicas that have one; an error needs two. Reference curves
// (error NaN in every replica) keep NaN. summary.json: value/error pairs and "X"/"X_error" pairs
// get the spread as their error, every other scalar its spread under "replica_spread" (by the
// names of app/sweep/summary_scalars.hpp), arrays are averaged element by element, "complete" is
// true when every replica's is. Files are written atomically, run.json last.

#include <cstdint>
#include <filesystem>
#include <vector>

namespace vg::app {

struct MeanError {
    double mean;
    double error;   // NaN with fewer than two finite values
    std::size_t n;  // finite values
};
MeanError mean_and_error(const std::vector<double>& values);

// Throws std::runtime_error when the replicas' files disagree in layout (other bins, columns).
void merge_replicas(const std::vector<std::filesystem::path>& replica_dirs,
                    const std::vector<std::uint64_t>& seeds, const std::filesystem::path& out_dir);

}  // namespace vg::app
