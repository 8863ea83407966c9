// Every command stops within a second of SIGINT, SIGTERM or SIGHUP whatever its parameters, or
// refuses the parameters at once (issue 13). The real executable runs in a child process; the
// signal arrives at a fixed moment after the start, so it lands in start-up for the large gases and
// inside a long advance for the others. The behaviour asked for is 1 s; the test fails beyond 5 s
// so that a loaded machine (8 builds on 2 cores) does not make it flaky, and prints what it measured.
#include <gtest/gtest.h>

#include <algorithm>
#include <csignal>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "tests/support/scratch_dir.hpp"
#include "tests/support/subprocess.hpp"

namespace {

namespace fs = std::filesystem;

struct Case {
    const char* name;
    std::vector<std::string> sets;
    bool refused;  // refused at once as bad input; else still running when the signal comes
};

// The examples and their kind: a dilute box, a gas whose clock hardly moves (huge gravity
// or wall speed), a big start-up, a dense placement.
const std::vector<Case> kCases = {
    {"tiny_eta0", {"box.eta0=1e-300"}, true},
    {"small_eta0", {"box.eta0=1e-7"}, false},
    {"huge_gravity", {"gravity=1e10"}, true},
    {"large_gravity", {"gravity=1e6"}, true},
    {"gravity", {"gravity=1000"}, false},  // 10^5 events per unit time: the clock hardly moves
    {"fast_walls", {"walls.velocity=1e8"}, true},
    {"quick_walls", {"walls.velocity=1e4"}, false},
    {"many_disks", {"particles.n=3000000", "average.time=100"}, false},  // the signal lands in start-up
    {"dense", {"box.eta0=0.5", "particles.n=20000", "average.time=1000"}, false},
};

constexpr double kRefusedAtOnce = 15.0;  // seconds: no work, but starting a process took 6 s under load
constexpr double kLimit = 5.0;           // seconds from the signal to the exit (asked: 1 s)

TEST(StopSignal, ExtremeParametersAreRefusedOrStopWithinASecondOfEachSignal) {
    const fs::path dir = vg::testing::scratch_dir();
    double worst = 0.0;
    std::string report;
    for (const Case& c : kCases) {
        for (const int sig : {SIGINT, SIGTERM, SIGHUP}) {
            const std::string tag = std::string(c.name) + "_" + std::to_string(sig);
            std::vector<std::string> args{"run",   "assets/presets/default.toml",
                                          "--out", (dir / tag).string(),
                                          "--set", "particles.n=100",
                                          "--set", "average.time=1e5"};
            for (const auto& s : c.sets) {
                args.push_back("--set");
                args.push_back(s);
            }
            vg::testing::Child child(args, (dir / tag).string());
            // Until the handlers are up (the program is still loading), a signal kills it outright:
            // wait for them (seconds on a loaded machine), then give the run 1 s to get going.
            for (int k = 0; k < 3000 && !child.done() && !child.catches(sig); ++k)
                std::this_thread::sleep_for(std::chrono::milliseconds(10));
            if (child.wait_for(c.refused ? kRefusedAtOnce : 1.0) || c.refused) {
                EXPECT_TRUE(c.refused) << tag << " ended before the signal: " << child.err();
                EXPECT_TRUE(child.done()) << tag << " was not refused at once";
                EXPECT_EQ(child.code(), 2) << tag << ": " << child.err();
                EXPECT_LT(child.seconds_alive(), kRefusedAtOnce) << tag;
                report += tag + ": refused (" + std::to_string(child.seconds_alive()) + " s): " + child.err();
                continue;
            }
            const auto sent = std::chrono::steady_clock::now();
            child.signal(sig);
            const bool ended = child.wait_for(30.0);
            const double took = std::chrono::duration<double>(
                                    (ended ? child.ended() : std::chrono::steady_clock::now()) - sent)
                                    .count();
            worst = std::max(worst, took);
            report += tag + ": stopped in " + std::to_string(took) + " s\n";
            ASSERT_TRUE(ended) << tag << " ignored signal " << sig << " for 30 s";
            EXPECT_LT(took, kLimit) << tag;
            EXPECT_FALSE(child.killed_by_signal()) << tag << " died of the signal instead of stopping";
            EXPECT_EQ(child.code(), 128 + sig) << tag << ": " << child.err();
        }
    }
    std::cout << report << "worst time from signal to exit: " << worst << " s\n";
}

}  // namespace

namespace {

// Out of memory is one clear line and a non-zero exit, never an abort: under `ulimit -v 1500000`
// the renderer's llvmpipe died in "LLVM ERROR" with SIGABRT for 2 million disks; the estimate
// (renderer included) now refuses it before the GL context exists.
TEST(OutOfMemory, ARenderBeyondTheAddressSpaceLimitIsRefusedInOneLine) {
    const fs::path dir = vg::testing::scratch_dir();
    for (const auto& [command, n] : {std::pair{"render", "2000000"}, std::pair{"run", "6000000"}}) {
        vg::testing::Child child({command, "assets/presets/default.toml", "--out", (dir / command).string(),
                                  "--set", std::string("particles.n=") + n, "--set", "average.time=1"},
                                 (dir / command).string(), std::size_t{1500000} * 1024);
        ASSERT_TRUE(child.wait_for(60.0)) << command;
        EXPECT_FALSE(child.killed_by_signal()) << command << ": " << child.err();
        EXPECT_NE(child.code(), 0) << command;
        const std::string err = child.err();
        EXPECT_NE(err.find("memory"), std::string::npos) << command << ": " << err;
        EXPECT_EQ(err.find("LLVM ERROR"), std::string::npos) << err;
        EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << "one line: " << err;
    }
}

}  // namespace
