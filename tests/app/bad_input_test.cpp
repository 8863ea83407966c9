// Bad input reaches the user as UsageError (main turns it into one line on stderr and exit code 2),
// including definitions that pass check() but cannot be built: a start that random insertion or a
// square lattice cannot place at the requested packing fraction (issue: "packing fraction at or
// beyond close packing ... exit code 2 from the CLI").
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "app/cli_errors.hpp"
#include "app/commands.hpp"
#include "app/make_world.hpp"

namespace {

using vg::app::UsageError;

// Runs one vibrogas command line through the real CLI; returns the message of the bad-input error
// (UsageError, or CLI11's ParseError for a value its validators refuse: main gives both exit code
// 2), or "" when none was thrown.
std::string usage_error_of(std::vector<std::string> args) {
    CLI::App cli;
    int code = 0;
    vg::app::add_bench_command(cli, code);
    vg::app::add_run_command(cli, code);
    args.insert(args.begin(), "vibrogas");
    std::vector<const char*> argv;
    for (const auto& a : args) argv.push_back(a.c_str());
    try {
        cli.parse(static_cast<int>(argv.size()), argv.data());
    } catch (const UsageError& e) {
        return e.what();
    } catch (const CLI::ParseError& e) {
        return e.what();
    }
    return "";
}

std::string out_dir() { return (std::filesystem::temp_directory_path() / "vibrogas_bad_input").string(); }

TEST(BadInput, RandomInsertionBeyondItsJammingLimitIsBadInputNamingEta0) {
    const std::string msg = usage_error_of({"run", "assets/presets/default.toml", "--out", out_dir(), "--eta0", "0.6"});
    EXPECT_NE(msg.find("eta0"), std::string::npos) << msg;
    EXPECT_NE(msg.find("lattice"), std::string::npos) << msg;  // says what to change
    EXPECT_FALSE(std::filesystem::exists(std::filesystem::path(out_dir()) / "manifest.json"));
}

TEST(BadInput, LatticeThatDoesNotFitIsBadInputNamingEta0) {
    const std::string msg = usage_error_of({"run", "assets/presets/default.toml", "--out", out_dir(), "--eta0", "0.88",
                                            "--set", "initial.placement=lattice"});
    EXPECT_NE(msg.find("eta0"), std::string::npos) << msg;
}

TEST(BadInput, BenchBeyondTheLatticeLimitIsBadInput) {
    // The bench places dense gases on a square lattice, which holds at most eta = pi/4.
    const std::string msg = usage_error_of({"bench", "--n", "500", "--eta", "0.85", "--collisions", "10"});
    EXPECT_NE(msg.find("--eta"), std::string::npos) << msg;  // the flag the user typed, not eta0
    EXPECT_EQ(msg.find("eta0"), std::string::npos) << msg;
}

TEST(BadInput, BenchRefusesAnUnknownCase) {
    EXPECT_NE(usage_error_of({"bench", "--case", "sheared", "--collisions", "10"}).find("--case"), std::string::npos);
}

TEST(BadInput, MoreDisksThanTheMachineHasMemoryForAreRefusedBeforeAllocating) {
    // 10^6 disks need about 260 MB; with 100 MB "available" the World must not be built at all.
    vg::WorldDef d;
    d.species[0].count = 1000000;
    d.bottom.kind = d.top.kind = vg::WallKind::Periodic;
    try {
        vg::app::make_world(d, 100000000);
        FAIL() << "expected a UsageError";
    } catch (const UsageError& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find("memory"), std::string::npos) << what;
        EXPECT_NE(what.find("lower the number of particles"), std::string::npos) << what;
    }
    d.species[0].count = 1000;
    EXPECT_NO_THROW(vg::app::make_world(d, 100000000));
}

TEST(BadInput, PhysicalMemoryIsKnownOnLinux) { EXPECT_GT(vg::app::physical_memory(), 100000000u); }

}  // namespace
