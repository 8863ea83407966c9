// Run files: TOML -> typed definitions, overrides, and one-line errors naming file:line and key.
#include <gtest/gtest.h>

#include <string>

#include "app/cli_errors.hpp"
#include "app/run_file.hpp"

using vg::app::parse_run_file;
using vg::app::UsageError;

namespace {

// The message of the UsageError thrown by parsing `text`, or "" if none.
std::string error_of(const std::string& text, const std::vector<std::string>& sets = {}) {
    try {
        parse_run_file(text, "test.toml", sets);
    } catch (const UsageError& e) {
        return e.what();
    }
    return "";
}

// Success when `error` contains `part`; the failure message shows the whole error.
::testing::AssertionResult mentions(const std::string& error, const std::string& part) {
    if (error.find(part) != std::string::npos) return ::testing::AssertionSuccess();
    return ::testing::AssertionFailure() << "error \"" << error << "\" does not mention \"" << part << "\"";
}

}  // namespace

TEST(RunFile, DefaultPresetLoadsWithThePaperParameters) {
    const auto run = vg::app::load_run_file("assets/presets/default.toml", {});
    EXPECT_EQ(run.world.n_total, 500u);
    ASSERT_EQ(run.world.species.size(), 1u);
    EXPECT_DOUBLE_EQ(run.world.species[0].fraction, 1.0);
    EXPECT_DOUBLE_EQ(run.world.eta0, 0.04);
    EXPECT_DOUBLE_EQ(run.world.alpha_all, 0.9);
    EXPECT_DOUBLE_EQ(run.world.alpha_t_all, -1.0);
    EXPECT_EQ(run.world.bottom.kind, vg::WallKind::Sawtooth);
    EXPECT_EQ(run.world.top.kind, vg::WallKind::Sawtooth);
    EXPECT_DOUBLE_EQ(run.world.top.velocity, 1.0);
    EXPECT_EQ(run.observables.bins, 50);
    EXPECT_EQ(run.output.dir, "out/default");
}

TEST(RunFile, EmptyFileGivesDefaultsThatPassCheck) {
    const auto run = parse_run_file("", "empty.toml", {});
    EXPECT_EQ(run.world.species.size(), 1u);
    EXPECT_FALSE(vg::check(run.world).has_value());
}

TEST(RunFile, EveryWorldFieldIsMapped) {
    const auto run = parse_run_file(R"(
seed = 9
[box]
lx = 30.0
ly = 60.0
[particles]
n = 200
[[species]]
name = "heavy"
mass = 3.0
diameter = 1.0
fraction = 0.5
inertia_factor = 0.4
[[species]]
name = "light"
count = 100
[restitution]
alpha = [[0.9, 0.8], [0.8, 0.7]]
alpha_t = 0.0
[walls]
kind = "thermal"
temperature = 2.0
redraw_tangential = true
[walls.top]
kind = "sinusoidal"
velocity = 1.5
amplitude = 0.2
frequency = 0.5
phase = 1.0
[initial]
temperature = 0.5
placement = "lattice"
velocities = "fixed_speed"
[driving]
kind = "white_noise"
strength = 0.5
convention = "equal_force"
kick_rate = 4.0
remove_drift = false
[engine]
validate_every = 1000
overlap_tolerance = 1e-8
cell_occupancy = 3.0
collapse_dt = 1e-10
collapse_streak = 100
tc = 1e-6
)",
                                    "full.toml", {});
    const auto& w = run.world;
    EXPECT_EQ(w.seed, 9u);
    EXPECT_DOUBLE_EQ(w.lx, 30.0);
    EXPECT_DOUBLE_EQ(w.ly, 60.0);
    EXPECT_EQ(w.n_total, 200u);
    ASSERT_EQ(w.species.size(), 2u);
    EXPECT_EQ(w.species[0].name, "heavy");
    EXPECT_DOUBLE_EQ(w.species[0].mass, 3.0);
    EXPECT_DOUBLE_EQ(w.species[0].inertia_factor, 0.4);
    EXPECT_EQ(w.species[1].count, 100u);
    EXPECT_EQ(w.alpha, (std::vector<double>{0.9, 0.8, 0.8, 0.7}));
    EXPECT_DOUBLE_EQ(w.alpha_t_all, 0.0);
    EXPECT_EQ(w.bottom.kind, vg::WallKind::Thermal);
    EXPECT_DOUBLE_EQ(w.bottom.temperature, 2.0);
    EXPECT_TRUE(w.bottom.redraw_tangential);
    EXPECT_EQ(w.top.kind, vg::WallKind::Sinusoidal);
    EXPECT_DOUBLE_EQ(w.top.velocity, 1.5);
    EXPECT_DOUBLE_EQ(w.top.amplitude, 0.2);
    EXPECT_DOUBLE_EQ(w.top.frequency, 0.5);
    EXPECT_DOUBLE_EQ(w.top.phase, 1.0);
    EXPECT_DOUBLE_EQ(w.top.temperature, 2.0);  // inherited from [walls]
    EXPECT_DOUBLE_EQ(w.initial.temperature, 0.5);
    EXPECT_EQ(w.initial.placement, vg::Placement::Lattice);
    EXPECT_EQ(w.initial.velocities, vg::VelocityStart::FixedSpeed);
    EXPECT_EQ(w.engine.validate_every, 1000u);
    EXPECT_DOUBLE_EQ(w.engine.overlap_tolerance, 1e-8);
    EXPECT_DOUBLE_EQ(w.engine.cell_occupancy, 3.0);
    EXPECT_DOUBLE_EQ(w.engine.collapse_dt, 1e-10);
    EXPECT_EQ(w.engine.collapse_streak, 100u);
    EXPECT_DOUBLE_EQ(w.engine.tc, 1e-6);
    EXPECT_EQ(w.driving.kind, vg::Driving::WhiteNoise);
    EXPECT_DOUBLE_EQ(w.driving.strength, 0.5);
    EXPECT_EQ(w.driving.convention, vg::NoiseConvention::EqualForce);
    EXPECT_DOUBLE_EQ(w.driving.kick_rate, 4.0);
    EXPECT_FALSE(w.driving.remove_drift);
}

TEST(RunFile, GravityAndGivenInitialState) {
    const auto run = parse_run_file(R"(
gravity = 0.25
[particles]
n = 2
[box]
lx = 10.0
ly = 10.0
[initial]
placement = "given"
[initial.given]
position = [[1.0, 2.0], [5.0, 5.5]]
velocity = [[0.1, -0.2], [0.0, 1.0]]
)",
                                    "given.toml", {});
    EXPECT_DOUBLE_EQ(run.world.gravity, 0.25);
    EXPECT_EQ(run.world.initial.placement, vg::Placement::Given);
    ASSERT_EQ(run.world.initial.given.position.size(), 2u);
    EXPECT_DOUBLE_EQ(run.world.initial.given.position[1].y, 5.5);
    EXPECT_DOUBLE_EQ(run.world.initial.given.velocity[0].y, -0.2);
    EXPECT_TRUE(mentions(error_of("[initial]\nplacement = \"given\"\n"), "needs [initial.given]"));
    EXPECT_TRUE(mentions(error_of("gravity = -1.0\n"), "test.toml:1"));
}

TEST(RunFile, UnknownKeyNamesFileLineAndKey) {
    const std::string e = error_of("[box]\neta0 = 0.04\nlz = 3.0\n");
    EXPECT_TRUE(mentions(e, "test.toml:3"));
    EXPECT_TRUE(mentions(e, "box.lz"));
    EXPECT_TRUE(mentions(error_of("[boxx]\n"), "unknown key 'boxx'"));
}

TEST(RunFile, WrongTypeNamesFileLineAndKey) {
    const std::string e = error_of("[restitution]\n\nalpha = \"high\"\n");
    EXPECT_TRUE(mentions(e, "test.toml:3"));
    EXPECT_TRUE(mentions(e, "restitution.alpha"));
    EXPECT_TRUE(mentions(error_of("[observables]\nbins = 2.5\n"), "expected an integer"));
}

TEST(RunFile, OutOfRangeValuesAreRefused) {
    EXPECT_TRUE(mentions(error_of("[restitution]\nalpha = 1.2\n"), "test.toml:2"));
    EXPECT_TRUE(mentions(error_of("[box]\neta0 = -0.1\n"), "box.eta0"));
    EXPECT_TRUE(mentions(error_of("[walls]\nkind = \"sawtoth\"\n"), "unknown wall kind"));
    EXPECT_TRUE(mentions(error_of("[average]\nblocks = 1\n"), "average.blocks"));
    EXPECT_TRUE(mentions(error_of("[observables]\nmid_cell = [0.6, 0.4]\n"), "lo < hi"));
}

TEST(RunFile, MalformedTomlNamesTheLine) {
    const std::string e = error_of("seed = 1\n[box\neta0 = 0.1\n");
    EXPECT_TRUE(mentions(e, "test.toml:2"));
    EXPECT_TRUE(mentions(e, "malformed TOML"));
    EXPECT_EQ(e.find('\n'), std::string::npos) << "one line";
}

TEST(RunFile, EngineCheckErrorsNameTheParameter) {
    // Two species with counts and a 1x1 alpha matrix mismatch, caught before the engine.
    const std::string e = error_of("[[species]]\ncount = 10\n[[species]]\ncount = 10\n[restitution]\nalpha = [[0.9]]\n");
    EXPECT_TRUE(mentions(e, "restitution.alpha"));
    // A box too narrow for the cell list: refused by vg::check(), reported at the key's line.
    const std::string narrow = error_of("[box]\nlx = 2.0\nly = 100.0\n");
    EXPECT_TRUE(mentions(narrow, "test.toml:2: key 'box.lx'"));
    EXPECT_TRUE(mentions(narrow, "parameter lx"));
}

TEST(RunFile, SetOverridesUseDottedKeys) {
    const auto run = parse_run_file("[walls]\nkind = \"sawtooth\"\n[[species]]\nmass = 1.0\n", "t.toml",
                                    {"walls.bottom.kind=thermal", "species[0].mass=2.5", "restitution.alpha=0.8",
                                     "observables.gx=[1.0, 2.0]", "seed=42"});
    EXPECT_EQ(run.world.bottom.kind, vg::WallKind::Thermal);
    EXPECT_EQ(run.world.top.kind, vg::WallKind::Sawtooth);
    EXPECT_DOUBLE_EQ(run.world.species[0].mass, 2.5);
    EXPECT_DOUBLE_EQ(run.world.alpha_all, 0.8);
    EXPECT_EQ(run.observables.gx, (std::vector<double>{1.0, 2.0}));
    EXPECT_EQ(run.world.seed, 42u);
}

TEST(RunFile, BadSetOverridesNameTheOverride) {
    const std::string e = error_of("", {"box.eta1=0.1"});
    EXPECT_TRUE(mentions(e, "--set box.eta1"));
    EXPECT_TRUE(mentions(error_of("", {"restitution.alpha=2.0"}), "--set restitution.alpha"));
    EXPECT_TRUE(mentions(error_of("", {"noequals"}), "key=value"));
}
