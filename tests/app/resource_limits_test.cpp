// Parameters the program cannot simulate sensibly are refused before any work, with the limit
// named (app/resource_limits.hpp, issue 13): a box too large for double-precision positions, time
// scales that ask for days of events, memory beyond what the process may use (ulimit -v included).
#include <gtest/gtest.h>
#include <sys/resource.h>

#include <unistd.h>

#include <chrono>
#include <fstream>
#include <string>
#include <vector>

#include "app/cli_errors.hpp"
#include "app/make_world.hpp"
#include "app/resource_limits.hpp"
#include "app/run/progress.hpp"
#include "app/run_file/run_file.hpp"

namespace {

using vg::app::UsageError;

vg::app::RunFile preset(const std::vector<std::string>& sets) {
    return vg::app::load_run_file("assets/presets/default.toml", sets);
}

// The message of the refusal, "" when accepted.
std::string refusal(const std::vector<std::string>& sets, std::size_t memory = 0,
                    const vg::app::RenderCost* render = nullptr) {
    try {
        vg::app::require_simulable(preset(sets), memory, render);
    } catch (const UsageError& e) {
        EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << "one line: " << e.what();
        return e.what();
    }
    return "";
}

TEST(ResourceLimits, TheShippedGasIsAccepted) {
    EXPECT_EQ(refusal({}, vg::app::memory_available_to_process()), "");
}

TEST(ResourceLimits, ABoxBeyondDoublePrecisionIsRefusedNamingTheLimit) {
    for (const char* eta : {"box.eta0=1e-300", "box.eta0=1e-20", "box.eta0=1e-12"}) {
        const std::string m = refusal({eta, "particles.n=100"});
        EXPECT_NE(m.find("box: its side is"), std::string::npos) << eta << ": " << m;
        EXPECT_NE(m.find("1e+06"), std::string::npos) << m;  // the limit, in diameters
        EXPECT_NE(m.find("raise box.eta0"), std::string::npos) << m;
    }
    EXPECT_EQ(refusal({"box.eta0=1e-7", "particles.n=100"}), "");
}

// The memory of the start no longer grows with the box area: the placement grid had one-diameter
// cells, 3.1 GB for 100 disks at eta0 = 1e-7.
TEST(ResourceLimits, ADiluteBoxBuildsInLittleMemoryAndTime) {
    rusage before{};
    ::getrusage(RUSAGE_SELF, &before);
    const auto t0 = std::chrono::steady_clock::now();
    const vg::app::RunFile run = preset({"box.eta0=1e-7", "particles.n=100"});
    const vg::World world = vg::app::make_world(run.world);
    rusage after{};
    ::getrusage(RUSAGE_SELF, &after);
    EXPECT_EQ(world.size(), 100u);
    EXPECT_LT(after.ru_maxrss - before.ru_maxrss, 100 * 1024) << "kB of peak memory for 100 disks";
    EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 5.0);
}

TEST(ResourceLimits, DegenerateTimeScalesAreRefusedNamingTheCause) {
    std::string m = refusal({"walls.velocity=1e8"});
    EXPECT_NE(m.find("time scales"), std::string::npos) << m;
    EXPECT_NE(m.find("mean free time"), std::string::npos) << m;
    EXPECT_NE(refusal({"walls.velocity=1e300"}).find("time scales"), std::string::npos);
    for (const char* g : {"gravity=1e10", "gravity=1e6", "gravity=1e300"}) {
        m = refusal({g});
        EXPECT_NE(m.find("lower gravity"), std::string::npos) << g << ": " << m;
        EXPECT_NE(m.find("bounce on the floor every"), std::string::npos) << m;
    }
    EXPECT_EQ(refusal({"gravity=1"}), "");
    EXPECT_EQ(refusal({"walls.velocity=10"}), "");
    // The same speed with a run length to match is accepted: the limit is on the work asked for.
    EXPECT_EQ(refusal({"walls.velocity=1e8", "average.time=1e-3", "steady.max_time=1e-3"}), "");
}

TEST(ResourceLimits, MemoryBeyondWhatTheProcessMayUseIsRefusedNamingIt) {
    const std::string m = refusal({"particles.n=2000000"}, std::size_t{300} << 20);
    EXPECT_NE(m.find("memory: 2000000 disks need about"), std::string::npos) << m;
    EXPECT_NE(m.find("ulimit -v"), std::string::npos) << m;
    // The renderer's frames and GL stack count too: a gas that fits for `run` may not for `render`.
    const vg::app::RunFile small = preset({"particles.n=1000"});
    const vg::app::RenderCost cost{1920, 1080, 4, 10.0};
    const double run_bytes = vg::app::estimated_bytes(small, vg::resolve(small.world));
    const double render_bytes = vg::app::estimated_bytes(small, vg::resolve(small.world), &cost);
    EXPECT_GT(render_bytes, run_bytes + 4.0 * 1920 * 1080);
    const auto between = static_cast<std::size_t>(0.5 * (run_bytes + render_bytes));
    EXPECT_EQ(refusal({"particles.n=1000"}, between), "");
    EXPECT_NE(refusal({"particles.n=1000"}, between, &cost).find("and the renderer"), std::string::npos);
}

TEST(ResourceLimits, TheAddressSpaceLimitCountsAsAvailableMemory) {
    rlimit old{};
    ASSERT_EQ(::getrlimit(RLIMIT_AS, &old), 0);
    double pages = 0.0;
    std::ifstream("/proc/self/statm") >> pages;
    const double vm_now = pages * static_cast<double>(::sysconf(_SC_PAGESIZE));
    rlimit capped = old;
    capped.rlim_cur = static_cast<rlim_t>(vm_now) + (rlim_t{512} << 20);  // 512 MB more than now
    ASSERT_EQ(::setrlimit(RLIMIT_AS, &capped), 0);
    const std::size_t limited = vg::app::memory_available_to_process();
    ASSERT_EQ(::setrlimit(RLIMIT_AS, &old), 0);
    EXPECT_LE(limited, std::size_t{520} << 20);
    EXPECT_GT(limited, std::size_t{400} << 20);
}

TEST(Progress, AnEtaOfAnySizeIsAFewCharacters) {
    EXPECT_EQ(vg::app::eta_text(42.0), "42s");
    EXPECT_EQ(vg::app::eta_text(7200.0), "2.0 h");
    EXPECT_EQ(vg::app::eta_text(3 * 86400.0), "3.0 days");
    EXPECT_EQ(vg::app::eta_text(1e300), "more than a year");
}

}  // namespace
