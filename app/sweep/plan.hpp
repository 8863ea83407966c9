#pragma once
// What a sweep runs: the points (the cartesian product of the --vary lists, or with --zip the lists
// side by side), R replicas of each, and for every run its folder, seed and run file, all checked
// before anything runs (bad input is exit 2 with nothing started).
//
// A --vary KEY is a run-file key (restitution.alpha, walls.bottom.kind, species[1].mass) or one of
// the short names of `vibrogas run`'s flags (alpha, eta0, n, seed, average-time, bins), which stand
// for the same keys as the flags do. The values are TOML values, split at the commas outside
// brackets and quotes (so alpha=[[0.9,0.8],[0.8,0.7]],0.8 is two values).
//
// Folders: OUT/<point>/rep<r>/, with <point> = "key=value,key=value" as typed ("base" when nothing
// is varied), so a folder says what it holds and a sweep started again finds its runs by name.
// Seeds: replica r of every point runs with seed S + r, S the point's seed (the run file's, or
// --seed, or a varied seed). Replica r of two points thus share a seed (common random numbers: the
// difference between points is less noisy), and no seed depends on the job count or the ranks.

#include <cstdint>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "app/run/command.hpp"
#include "app/run_file/run_file.hpp"

namespace vg::app {

struct VaryAxis {
    std::string key;                  // as typed
    std::vector<std::string> values;  // TOML value texts, trimmed
};

// "KEY=v1,v2,..." -> an axis; UsageError for a missing '=', an empty key or list, an empty value.
VaryAxis parse_vary(const std::string& text);

struct SweepPoint {
    std::vector<std::pair<std::string, std::string>> values;  // (key, value) in --vary order
    std::string folder;                                       // "key=value,key=value" or "base"
};

// The points: cartesian product (the last --vary changes fastest) or, with zip, the i-th value of
// every list (lists of equal length, else UsageError).
std::vector<SweepPoint> sweep_points(const std::vector<VaryAxis>& axes, bool zip);

struct SweepRun {
    std::size_t index = 0;  // in the plan's order: point-major, then replica
    std::size_t point = 0;
    int replica = 0;
    std::uint64_t seed = 0;
    std::filesystem::path dir;  // OUT/<point>/rep<r>
    RunFile run;                // with the point's values and the replica's seed
    RunOptions options;  // the options that give `run` (the point's, --seed, --out): its checkpoints' recipe
};

struct SweepPlan {
    std::vector<VaryAxis> axes;
    std::vector<SweepPoint> points;
    int replicas = 1;
    std::filesystem::path out;
    std::vector<SweepRun> runs;  // points.size() * replicas
};

// Builds and checks every run: each point's run file is loaded as `vibrogas run` loads it
// (base's file and flags, then the point's values, then base's --set), so an unknown key or a bad
// value is refused before the sweep starts, naming the --vary that gave it.
SweepPlan plan_sweep(const RunOptions& base, const std::vector<VaryAxis>& axes, bool zip, int replicas,
                     const std::filesystem::path& out);

}  // namespace vg::app
