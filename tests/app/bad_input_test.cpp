// Bad input reaches the user as UsageError (main turns it into one line on stderr and exit code 2),
// including definitions that pass check() but cannot be built: a start that random insertion or a
// square lattice cannot place at the requested packing fraction (issue: "packing fraction at or
// beyond close packing ... exit code 2 from the CLI").
#include <gtest/gtest.h>

#include <chrono>
#include <csignal>
#include <filesystem>
#include <future>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "app/cli_errors.hpp"
#include "app/commands.hpp"
#include "app/make_world.hpp"
#include "app/run/command.hpp"
#include "app/run_file/run_file.hpp"
#include "tests/support/scratch_dir.hpp"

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

std::string out_dir() {
    return vg::testing::scratch_dir().string();
}

TEST(BadInput, RandomInsertionBeyondItsJammingLimitIsBadInputNamingEta0) {
    const std::string out = out_dir();
    const std::string msg =
        usage_error_of({"run", "assets/presets/default.toml", "--out", out, "--eta0", "0.6"});
    EXPECT_NE(msg.find("eta0"), std::string::npos) << msg;
    EXPECT_NE(msg.find("lattice"), std::string::npos) << msg;  // says what to change
    EXPECT_FALSE(std::filesystem::exists(std::filesystem::path(out) / "run.json"))
        << "refused before any output";
}

TEST(BadInput, LatticeThatDoesNotFitIsBadInputNamingEta0) {
    const std::string msg = usage_error_of({"run", "assets/presets/default.toml", "--out", out_dir(),
                                            "--eta0", "0.88", "--set", "initial.placement=lattice"});
    EXPECT_NE(msg.find("eta0"), std::string::npos) << msg;
}

TEST(BadInput, BenchBeyondTheLatticeLimitIsBadInput) {
    // The bench places dense gases on a square lattice, which holds at most eta = pi/4.
    const std::string msg = usage_error_of({"bench", "--n", "500", "--eta", "0.85", "--collisions", "10"});
    EXPECT_NE(msg.find("--eta"), std::string::npos) << msg;  // the flag the user typed, not eta0
    EXPECT_EQ(msg.find("eta0"), std::string::npos) << msg;
}

TEST(BadInput, BenchRefusesAnUnknownCase) {
    EXPECT_NE(usage_error_of({"bench", "--case", "sheared", "--collisions", "10"}).find("--case"),
              std::string::npos);
}

// Found by testing unusual input: `vibrogas bench --n 1` ran for ever (a lone disk never collides,
// and the bench counts collisions), and so did a periodic bench at alpha < 1 timed long enough for
// the gas to cool away (free cooling: at the rounding residue of the momentum the collisions die out).
TEST(BadInput, BenchOfOneDiskIsBadInputNotAHang) {
    auto result = std::async(std::launch::async, [] {
        return usage_error_of({"bench", "--n", "1", "--eta", "0.01", "--collisions", "10"});
    });
    if (result.wait_for(std::chrono::seconds(30)) == std::future_status::timeout) std::raise(SIGTERM);
    const std::string msg = result.get();
    EXPECT_NE(msg.find("--n must be at least 2"), std::string::npos) << msg;
}

TEST(BadInput, BenchOfACoolingGasStopsWithItsReasonNotAHang) {
    auto result = std::async(std::launch::async, []() -> std::string {
        try {
            return "usage error: " + usage_error_of({"bench", "--n", "100", "--eta", "0.3", "--alpha", "0.5",
                                                     "--collisions", "1000000"});
        } catch (const std::runtime_error& e) {  // main: exit status 1, the run failed
            return e.what();
        }
    });
    if (result.wait_for(std::chrono::seconds(30)) == std::future_status::timeout) std::raise(SIGTERM);
    const std::string msg = result.get();
    EXPECT_NE(msg.find("cooled below 1e-12"), std::string::npos) << msg;
    EXPECT_NE(msg.find("--case vibrated"), std::string::npos) << msg;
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

TEST(BadInput, PhysicalMemoryIsKnownOnLinux) {
    EXPECT_GT(vg::app::physical_memory(), 100000000u);
}

// Keeps a run short if it is not refused (the old code ran these; the test then fails, not hangs).
std::vector<std::string> run_args(std::vector<std::string> extra) {
    std::vector<std::string> a = {"run",   "assets/presets/default.toml", "--out", out_dir(),
                                  "--set", "steady.max_time=20",          "--set", "average.time=5",
                                  "--set", "output.progress=none"};
    a.insert(a.end(), extra.begin(), extra.end());
    return a;
}

// Rule: a message names what the user typed (the flag, not the run-file key it stands for) and the
// allowed range, in one short line.
TEST(BadInput, FlagMessagesNameTheFlagAndTheRange) {
    struct Case {
        std::vector<std::string> args;
        std::string flag;
    };
    for (const Case& c : std::vector<Case>{{{"--n", "0"}, "--n"},
                                           {{"--n", "-1"}, "--n"},
                                           {{"--n", "18446744073709551615"}, "--n"},
                                           {{"--seed", "18446744073709551615"}, "--seed"},
                                           {{"--bins", "0"}, "--bins 0"},
                                           {{"--eta0", "0.95"}, "--eta0 0.95"},
                                           {{"--alpha", "1.5"}, "--alpha 1.5"}}) {
        SCOPED_TRACE(c.args[0] + " " + c.args[1]);
        const std::string msg = usage_error_of(run_args(c.args));
        EXPECT_EQ(msg.rfind(c.flag, 0), 0u) << msg;  // starts with the flag
        EXPECT_EQ(msg.find("--set"), std::string::npos) << msg;
        EXPECT_LT(msg.size(), 200u) << msg;
        EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
    }
    EXPECT_NE(usage_error_of(run_args({"--n", "0"})).find("1 to 2147483648"), std::string::npos);
    EXPECT_NE(usage_error_of(run_args({"--alpha", "1.5"})).find("[0, 1]"), std::string::npos);
    // The largest seed a run file can hold is accepted.
    vg::app::RunOptions o;
    o.run_file = "assets/presets/default.toml";
    o.seed = 9223372036854775807u;
    EXPECT_EQ(vg::app::load_with_flags(o).world.seed, 9223372036854775807u);
}

// Rule: no hang. Elastic disks between sawtooth walls gain energy without bound (no steady state);
// refused with the reason and what to change.
TEST(BadInput, ElasticGasBetweenSawtoothWallsIsRefused) {
    const std::string msg = usage_error_of(run_args({"--alpha", "1.0"}));
    EXPECT_EQ(msg.rfind("--alpha 1.0:", 0), 0u) << msg;
    EXPECT_NE(msg.find("no steady state"), std::string::npos) << msg;
    EXPECT_NE(msg.find("lower alpha"), std::string::npos) << msg;
    EXPECT_NE(msg.find("thermal"), std::string::npos) << msg;
    EXPECT_EQ(usage_error_of(run_args({"--alpha", "1.0", "--set", "walls.kind=thermal", "--set",
                                       "average.time=1", "--set", "steady.max_time=1"})),
              "");
}

// One disk between sawtooth walls has no collision to lose energy in, inelastic or not: it heated
// for ever and the run never ended (found by the engine's adversarial tests).
TEST(BadInput, OneDiskBetweenSawtoothWallsIsRefusedNamingTheFlag) {
    const std::string msg = usage_error_of(run_args({"--n", "1", "--eta0", "0.01"}));
    EXPECT_EQ(msg.rfind("--n 1:", 0), 0u) << msg;
    EXPECT_NE(msg.find("no steady state"), std::string::npos) << msg;
    EXPECT_NE(msg.find("at least 2 disks"), std::string::npos) << msg;
}

TEST(BadInput, AFolderIsNotARunFile) {
    const std::string dir = out_dir() + "_as_run_file";
    std::filesystem::create_directories(dir);
    auto args = run_args({});
    args[1] = dir;
    const std::string msg = usage_error_of(args);
    EXPECT_NE(msg.find(dir), std::string::npos) << msg;
    EXPECT_NE(msg.find("folder"), std::string::npos) << msg;
}

// Rule: finite times, and a sample interval the clock can advance by (t + 1e-14 == t at t ~ 100).
TEST(BadInput, TimesThatNeverPassAreRefused) {
    vg::app::RunOptions o;
    o.run_file = "assets/presets/default.toml";
    auto error = [&] {
        try {
            vg::app::load_with_flags(o);
        } catch (const UsageError& e) {
            return std::string(e.what());
        }
        return std::string();
    };
    o.average_time = std::numeric_limits<double>::infinity();
    EXPECT_EQ(error().rfind("--average-time inf:", 0), 0u) << error();
    o.average_time.reset();
    o.sets = {"average.sample_interval=1e-14"};
    EXPECT_EQ(error().rfind("--set average.sample_interval:", 0), 0u) << error();
    EXPECT_NE(error().find("at least"), std::string::npos) << error();
    o.sets = {"average.sample_interval=0.5"};
    EXPECT_EQ(error(), "");
    // Windows of 1e-14 at t ~ 100 never end either (with min_time the loop keeps opening them).
    o.sets = {"steady.window_time=1e-14", "steady.min_time=100.0", "steady.max_time=1000.0"};
    EXPECT_EQ(error().rfind("--set steady.window_time:", 0), 0u) << error();
    // One disk has no pair collision to count.
    o.n = 1;
    o.sets = {"walls.kind=elastic", "average.time=0.0", "average.collisions=100"};
    EXPECT_EQ(error().rfind("--set average.collisions:", 0), 0u) << error();
}

// Rule: no hang. Averaging by collisions when the disks never meet (two disks bouncing on parallel
// vertical paths between elastic walls) stops with a reason (exit 1, not bad input: the input is
// legal, the dynamics cannot deliver).
TEST(BadInput, AveragingByCollisionsStopsWhenNoCollisionHappens) {
    const vg::app::RunFile run = vg::app::parse_run_file(R"(
[box]
lx = 10.0
ly = 10.0
[particles]
n = 2
[walls]
kind = "elastic"
[initial]
placement = "given"
[initial.given]
position = [[2.0, 3.0], [7.0, 6.0]]
velocity = [[0.0, 1.0], [0.0, -1.0]]
[average]
time = 0.0
collisions = 10
[output]
progress = "none"
)",
                                                         "two.toml", {});
    const std::filesystem::path out = std::filesystem::path(out_dir()) / "no_collisions";
    std::filesystem::create_directories(out);
    // The old loop never ended: stop it with SIGTERM after 30 s so the test fails instead of hanging.
    auto result = std::async(std::launch::async, [&]() -> std::string {
        try {
            vg::app::execute_run(run, out.string(), nullptr, false);
        } catch (const UsageError& e) {
            return std::string("UsageError: ") + e.what();
        } catch (const std::exception& e) {
            return e.what();
        }
        return "no error";
    });
    if (result.wait_for(std::chrono::seconds(30)) == std::future_status::timeout) std::raise(SIGTERM);
    const std::string msg = result.get();
    EXPECT_NE(msg.find("no pair collision"), std::string::npos) << msg;
    EXPECT_NE(msg.find("average by time"), std::string::npos) << msg;
}

}  // namespace

TEST(BadInput, BenchCountFlagsSayWhatToGive) {
    for (const char* flag : {"--n", "--collisions"}) {
        const std::string msg = usage_error_of({"bench", flag, "abc"});
        EXPECT_NE(msg.find(std::string(flag) + ": must be a whole number >= 1, not 'abc'"), std::string::npos)
            << msg;
    }
}

// Rule: a flag CLI11 refuses (unknown, malformed, out of range, missing) is one line on stderr,
// "vibrogas: error: ...", pointing at the subcommand's help, and exit 2, for every subcommand;
// CLI11's exit() printed a second line, "Run with --help for more information.".
TEST(BadInput, BadFlagsGiveOneLineAndExitTwoForEverySubcommand) {
    struct Printed {
        int code = -1;
        std::string out, err;
    };
    auto parse = [](std::vector<std::string> args) {
        CLI::App cli;
        cli.require_subcommand(1);
        int code = 0;
        vg::app::add_bench_command(cli, code);
        vg::app::add_render_command(cli, code);
        vg::app::add_run_command(cli, code);
        args.insert(args.begin(), "vibrogas");
        std::vector<const char*> argv;
        for (const auto& a : args) argv.push_back(a.c_str());
        Printed p;
        std::ostringstream out, err;
        try {
            cli.parse(static_cast<int>(argv.size()), argv.data());
        } catch (const CLI::ParseError& e) {
            p.code = vg::app::report_parse_error(cli, e, out, err);
        }
        p.out = out.str();
        p.err = err.str();
        return p;
    };
    struct Case {
        std::vector<std::string> args;
        std::string help;
    };
    for (const Case& c :
         std::vector<Case>{{{"run", "assets/presets/default.toml", "--bogus"}, "vibrogas run --help"},
                           {{"run"}, "vibrogas run --help"},
                           {{"run", "assets/presets/default.toml", "--n", "0"}, "vibrogas run --help"},
                           {{"render", "assets/presets/default.toml", "--bogus"}, "vibrogas render --help"},
                           {{"render", "assets/presets/default.toml", "--fps"}, "vibrogas render --help"},
                           {{"bench", "--bogus"}, "vibrogas bench --help"},
                           {{"bench", "--collisions", "many"}, "vibrogas bench --help"},
                           {{"bench", "--n", "0"}, "vibrogas bench --help"},
                           {{}, "vibrogas --help"}}) {
        std::string label;
        for (const auto& a : c.args) label += a + " ";
        SCOPED_TRACE(label);
        const Printed p = parse(c.args);
        EXPECT_EQ(p.code, vg::app::kExitBadInput);
        EXPECT_EQ(p.err.rfind("vibrogas: error: ", 0), 0u) << p.err;
        EXPECT_EQ(p.err.find('\n'), p.err.size() - 1) << "one line: " << p.err;
        EXPECT_EQ(p.err.find("Run with --help"), std::string::npos) << p.err;
        EXPECT_NE(p.err.find(c.help), std::string::npos) << p.err;
        // Short enough to read: CLI11's PositiveNumber wrote out the largest double in 309 digits.
        EXPECT_LT(p.err.size(), 200u) << p.err;
        EXPECT_EQ(p.out, "");
    }
    // Help still goes to stdout through CLI11, with exit 0.
    const Printed help = parse({"run", "--help"});
    EXPECT_EQ(help.code, 0);
    EXPECT_NE(help.out.find("--average-time"), std::string::npos);
    EXPECT_EQ(help.err, "");
}
