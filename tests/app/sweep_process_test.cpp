// `vibrogas sweep` as a process: stopped by SIGTERM after two runs are complete and started again,
// it runs only the runs that were not complete; bad input is exit status 2 with one line.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fcntl.h>
#include <algorithm>
#include <chrono>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

#include "tests/support/scratch_dir.hpp"
#include "tests/support/subprocess.hpp"

namespace fs = std::filesystem;

namespace {

using vg::testing::slurp;

using vg::testing::Child;
using vg::testing::Logs;

// Runs the binary with `args` to its end, stdout and stderr to `log`; its exit code.
constexpr auto run = vg::testing::run_to_end;

bool complete(const fs::path& dir) {
    try {
        return nlohmann::json::parse(slurp(dir / "run.json")).value("complete", false);
    } catch (const std::exception&) {
        return false;
    }
}

// Runs of about a second each on one worker, so the test sees them finish one by one.
fs::path run_file(const fs::path& dir) {
    const fs::path p = dir / "sweep.toml";
    std::ofstream(p) << "seed = 3\n[particles]\nn = 100\n[steady]\nwindow_time = 200.0\ntolerance = 0.1\n"
                        "max_time = 2000.0\n[average]\ntime = 10000.0\nblocks = 5\n[observables]\nbins = 8\n";
    return p;
}

}  // namespace

TEST(SweepProcess, StoppedAfterTwoCompleteRunsAndStartedAgainItRunsOnlyTheOthers) {
    const fs::path dir = vg::testing::scratch_dir();
    const fs::path out = dir / "out";
    const std::vector<std::string> args = {
        "sweep",     run_file(dir).string(), "--vary", "alpha=0.7,0.8,0.9,0.95", "--jobs", "1", "--out",
        out.string()};
    const std::vector<fs::path> runs = {out / "alpha=0.7/rep0", out / "alpha=0.8/rep0",
                                        out / "alpha=0.9/rep0", out / "alpha=0.95/rep0"};
    Child first(args, (dir / "first.log").string(), Logs::Combined);
    auto done = [&] {
        int n = 0;
        for (const auto& r : runs) n += complete(r);
        return n;
    };
    const auto t0 = std::chrono::steady_clock::now();
    while (done() < 2 && std::chrono::steady_clock::now() - t0 < std::chrono::seconds(120))
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
    first.signal(SIGTERM);
    const auto t_kill = std::chrono::steady_clock::now();
    EXPECT_EQ(first.wait(), 128 + SIGTERM) << slurp(dir / "first.log");
    EXPECT_LT(std::chrono::steady_clock::now() - t_kill, std::chrono::seconds(2))
        << "every worker stops within a second";
    const int before = done();
    ASSERT_GE(before, 2);
    ASSERT_LT(before, 4) << "the runs were too short to stop the sweep in the middle";
    std::vector<std::string> manifests;
    for (const auto& r : runs) manifests.push_back(complete(r) ? slurp(r / "run.json") : "");

    ASSERT_EQ(run(args, dir / "second.log"), 0) << slurp(dir / "second.log");
    const std::string log = slurp(dir / "second.log");
    EXPECT_NE(log.find(std::to_string(before) + " already complete (skipped), " + std::to_string(4 - before) +
                       " to run"),
              std::string::npos)
        << log;
    for (std::size_t i = 0; i < runs.size(); ++i) {
        EXPECT_TRUE(complete(runs[i])) << runs[i];
        if (!manifests[i].empty()) {
            EXPECT_EQ(slurp(runs[i] / "run.json"), manifests[i]) << "not run again: " << runs[i];
        }
    }
    std::ifstream csv(out / "sweep.csv");
    int rows = 0;
    for (std::string l; std::getline(csv, l);) rows += l.find(",ok,") != std::string::npos;
    EXPECT_EQ(rows, 4);
}

// A sweep of 4 points on 2 workers, stopped while two runs are in progress (SIGTERM: they write
// checkpoints; SIGKILL: the periodic checkpoints are what is left) and started again: the runs
// complete before are skipped, the interrupted ones resume from their checkpoints (run.json's
// "resumed"), and sweep.csv is byte for byte the uninterrupted sweep's.
class SweepResume : public ::testing::TestWithParam<int> {
  protected:
    std::vector<std::string> args(const fs::path& rf, const fs::path& out) const {
        return {
            "sweep", rf.string(), "--vary",    "alpha=0.7,0.8,0.9,0.95", "--jobs", "2", "--checkpoint-every",
            "400",   "--out",     out.string()};
    }
    static std::vector<fs::path> runs(const fs::path& out) {
        return {out / "alpha=0.7/rep0", out / "alpha=0.8/rep0", out / "alpha=0.9/rep0",
                out / "alpha=0.95/rep0"};
    }
    static int complete_runs(const fs::path& out) {
        int n = 0;
        for (const auto& r : runs(out)) n += complete(r);
        return n;
    }
    // Checkpoints of runs not complete, wherever the staged layout keeps them (a staging folder
    // beside the run's folder, or its incomplete/).
    static int checkpoints_in_progress(const fs::path& out) {
        int n = 0;
        std::error_code ec;
        for (auto it = fs::recursive_directory_iterator(out, ec);
             !ec && it != fs::recursive_directory_iterator(); it.increment(ec))
            n += it->path().filename() == "checkpoint.vgck";
        return n;
    }
};

TEST_P(SweepResume, StoppedWithRunsInProgressItResumesThemAndGivesTheUninterruptedSweepCsv) {
    const int sig = GetParam();
    const fs::path dir = vg::testing::scratch_dir();
    const fs::path rf = run_file(dir);
    const fs::path ref = dir / "uninterrupted", out = dir / "out";
    ASSERT_EQ(run(args(rf, ref), dir / "ref.log"), 0) << slurp(dir / "ref.log");

    {
        Child first(args(rf, out), (dir / "first.log").string(), Logs::Combined);
        const auto t0 = std::chrono::steady_clock::now();
        // Two runs complete, and the next two under way past a periodic checkpoint.
        while ((complete_runs(out) < 2 || checkpoints_in_progress(out) < 2) && !first.done() &&
               std::chrono::steady_clock::now() - t0 < std::chrono::seconds(180))
            std::this_thread::sleep_for(std::chrono::milliseconds(5));
        first.signal(sig);
        EXPECT_EQ(first.wait(), 128 + sig) << first.log();
    }
    const int before = complete_runs(out);
    ASSERT_GE(before, 2);
    ASSERT_LT(before, 4) << "the runs were too short to stop the sweep with runs in progress";
    std::vector<std::string> manifests;
    for (const auto& r : runs(out)) manifests.push_back(complete(r) ? slurp(r / "run.json") : "");

    ASSERT_EQ(run(args(rf, out), dir / "second.log"), 0) << slurp(dir / "second.log");
    const std::string log = slurp(dir / "second.log");
    EXPECT_NE(log.find(std::to_string(before) + " already complete (skipped), " + std::to_string(4 - before) +
                       " to run"),
              std::string::npos)
        << log;
    int resumed = 0;
    for (std::size_t i = 0; i < 4; ++i) {
        const fs::path r = runs(out)[i];
        ASSERT_TRUE(complete(r)) << r;
        if (!manifests[i].empty()) {
            EXPECT_EQ(slurp(r / "run.json"), manifests[i]) << "not run again: " << r;
            continue;
        }
        const nlohmann::json m = nlohmann::json::parse(slurp(r / "run.json"));
        resumed += m.contains("resumed") && m["resumed"].size() == 1;
        // The resumed run's results are the uninterrupted run's, bit for bit.
        for (const char* f : {"profiles.csv", "summary.json"})
            EXPECT_TRUE(slurp(r / f) == slurp(runs(ref)[i] / f)) << r / f;
    }
    EXPECT_EQ(resumed, 4 - before) << "every interrupted run resumed from its checkpoint";
    EXPECT_EQ(checkpoints_in_progress(out), 0) << "complete runs keep no checkpoint";
    const std::string csv = slurp(out / "sweep.csv");
    EXPECT_FALSE(csv.empty());
    EXPECT_TRUE(csv == slurp(ref / "sweep.csv")) << "sweep.csv differs from the uninterrupted sweep's:\n"
                                                 << csv << "\n"
                                                 << slurp(ref / "sweep.csv");
}

INSTANTIATE_TEST_SUITE_P(Signals, SweepResume, ::testing::Values(SIGTERM, SIGKILL),
                         [](const ::testing::TestParamInfo<int>& p) {
                             return std::string(p.param == SIGTERM ? "Sigterm" : "Sigkill");
                         });

TEST(SweepProcess, BadInputExitsWithStatusTwoAndOneLineSayingWhatToChange) {
    const fs::path dir = vg::testing::scratch_dir();
    EXPECT_EQ(run({"sweep", run_file(dir).string(), "--vary", "restitution.alhpa=0.8,0.9", "--out",
                   (dir / "out").string()},
                  dir / "log"),
              2);
    const std::string log = slurp(dir / "log");
    EXPECT_EQ(std::count(log.begin(), log.end(), '\n'), 1) << log;
    EXPECT_NE(log.find("--vary restitution.alhpa=0.8"), std::string::npos) << log;
    EXPECT_NE(log.find("unknown key"), std::string::npos) << log;
}
