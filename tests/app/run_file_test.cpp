// Run files: TOML -> typed definitions, overrides, and one-line errors naming file:line and key.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "app/cli_errors.hpp"
#include "app/run/command.hpp"
#include "app/run_file/run_file.hpp"
#include "tests/support/scratch_dir.hpp"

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

// output.trajectory_precision: "single" (the default) or "double", anything else named with the
// choices; it travels in the run file's JSON (so a trajectory and a checkpoint record it).
TEST(RunFile, TrajectoryPrecisionIsSingleOrDouble) {
    using vg::app::TrajectoryPrecision;
    EXPECT_EQ(parse_run_file("", "test.toml", {}).output.trajectory_precision, TrajectoryPrecision::Single);
    const auto run = parse_run_file("[output]\ntrajectory_precision = \"double\"\n", "test.toml", {});
    EXPECT_EQ(run.output.trajectory_precision, TrajectoryPrecision::Double);
    EXPECT_EQ(vg::app::to_json(run)["output"]["trajectory_precision"], "double");
    const std::string e = error_of("[output]\ntrajectory_precision = \"half\"\n");
    EXPECT_TRUE(mentions(e, "test.toml:2"));
    EXPECT_TRUE(mentions(e, "single"));
    EXPECT_TRUE(mentions(e, "double"));
    EXPECT_TRUE(mentions(error_of("", {"output.trajectory_precision=float16"}), "trajectory_precision"));
}

TEST(RunFile, MalformedTomlNamesTheLine) {
    const std::string e = error_of("seed = 1\n[box\neta0 = 0.1\n");
    EXPECT_TRUE(mentions(e, "test.toml:2"));
    EXPECT_TRUE(mentions(e, "malformed TOML"));
    EXPECT_EQ(e.find('\n'), std::string::npos) << "one line";
}

TEST(RunFile, EngineCheckErrorsNameTheParameter) {
    // Two species with counts and a 1x1 alpha matrix mismatch, caught before the engine.
    const std::string e =
        error_of("[[species]]\ncount = 10\n[[species]]\ncount = 10\n[restitution]\nalpha = [[0.9]]\n");
    EXPECT_TRUE(mentions(e, "restitution.alpha"));
    // A box too narrow for the cell list: refused by vg::check(), reported at the key's line.
    const std::string narrow = error_of("[box]\nlx = 2.0\nly = 100.0\n");
    EXPECT_TRUE(mentions(narrow, "test.toml:2: key 'box.lx'"));
    EXPECT_TRUE(mentions(narrow, "parameter lx"));
}

// Issue 12: the reader checks types, names and shapes; every range of the world is vg::check()'s, so
// a bad value is refused once, in the engine's words, at the line of its key. "(parameter ...)" is
// what only a vg::check() refusal prints.
TEST(RunFile, EveryWorldRangeIsTheEnginesCheckAtTheKeysLine) {
    struct Case {
        std::string text, key, parameter;
    };
    const std::vector<Case> cases = {
        {"[walls]\nkind = \"thermal\"\n[walls.top]\nvelocity = -1.0\n", "walls.top.velocity", "top.velocity"},
        {"[walls]\ntemperature = 0.0\n", "walls.bottom.temperature", "bottom.temperature"},
        {"[walls.bottom]\namplitude = -0.5\n", "walls.bottom.amplitude", "bottom.amplitude"},
        {"[[species]]\nmass = 0.0\ncount = 10\n", "species[0].mass", "species[0].mass"},
        {"[[species]]\ncount = 10\ndiameter = -1.0\n", "species[0].diameter", "species[0].diameter"},
        {"[[species]]\ncount = 10\ninertia_factor = 2.0\n", "species[0].inertia_factor",
         "species[0].inertia_factor"},
        {"[[species]]\nfraction = 1.5\n", "species[0].fraction", "species[0].fraction"},
        {"[restitution]\nalpha = 1.5\n", "restitution.alpha", "alpha"},
        {"[box]\naspect = -2.0\n", "box.aspect", "aspect"},
        {"[box]\nlx = -3.0\nly = 40.0\n", "box.lx", "lx"},
        {"[initial]\ntemperature = 0.0\n", "initial.temperature", "initial.temperature"},
        {"[driving]\nkick_rate = -1.0\n", "driving.kick_rate", "driving.kick_rate"},
        {"[engine]\ncell_occupancy = 0.0\n", "engine.cell_occupancy", "engine.cell_occupancy"},
        {"gravity = -1.0\n", "gravity", "gravity"},
    };
    for (const Case& c : cases) {
        const std::string e = error_of(c.text);
        EXPECT_TRUE(mentions(e, "key '" + c.key + "'")) << c.text << " -> " << e;
        EXPECT_TRUE(mentions(e, "(parameter " + c.parameter + ")")) << c.text << " -> " << e;
        EXPECT_EQ(e.find('\n'), std::string::npos) << "one line: " << e;
    }
}

TEST(RunFile, SetOverridesUseDottedKeys) {
    const auto run = parse_run_file("[walls]\nkind = \"sawtooth\"\n[[species]]\nmass = 1.0\n", "t.toml",
                                    {"walls.bottom.kind=thermal", "species[0].mass=2.5",
                                     "restitution.alpha=0.8", "observables.gx=[1.0, 2.0]", "seed=42"});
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

// Found by run_file_fuzz: toml++ quotes what it saw in its message, and at the end of a line that
// is the line break, so "malformed TOML" took two lines. The message is one line, the break shown.
TEST(RunFile, MalformedTomlIsOneLineEvenWhenTheParserQuotesALineBreak) {
    const std::string e = error_of("[driving]\nremove_drift = tru\n");
    EXPECT_TRUE(mentions(e, "test.toml:2: malformed TOML"));
    EXPECT_EQ(e.find('\n'), std::string::npos) << e;
    EXPECT_TRUE(mentions(e, "tru\\n")) << e;
}

// Found by run_file_fuzz: a value that is not TOML is taken as a string as typed, and one with
// bytes that are not UTF-8 reached run.json, where nlohmann::json threw on dump (std::terminate).
// It is bad input, refused by name; UTF-8 text beyond ASCII is still taken.
TEST(RunFile, SetValueThatIsNotUtf8IsRefusedByName) {
    EXPECT_TRUE(mentions(error_of("", {"title=A \x12 obe\x89\x89v"}),
                         "--set title=...: the value is not valid UTF-8"));
    for (const char* bad : {"\xc0\xaf", "\xed\xa0\x80", "\xf4\x90\x80\x80", "ab\xe2\x82"})
        EXPECT_TRUE(mentions(error_of("", {std::string("title=") + bad}), "not valid UTF-8")) << bad;
    const auto run =
        parse_run_file("", "t.toml", {"title=D\xc3\xa9j\xc3\xa0 vu \xe2\x82\xac \xf0\x9f\x8e\xb2"});
    EXPECT_EQ(run.title, "D\xc3\xa9j\xc3\xa0 vu \xe2\x82\xac \xf0\x9f\x8e\xb2");
    EXPECT_NO_THROW((void)to_json(run).dump());
}

namespace {

// The message of the UsageError thrown by parsing `text` with LoadOptions, or "" if none.
std::string error_with(const std::string& text, const vg::app::LoadOptions& options,
                       const std::vector<std::string>& sets = {}) {
    try {
        parse_run_file(text, "test.toml", sets, options);
    } catch (const UsageError& e) {
        return e.what();
    }
    return "";
}

vg::app::LoadOptions for_run() {
    vg::app::LoadOptions o;
    o.require_steady_state = true;
    return o;
}

std::filesystem::path scratch(const std::string& name) {
    return vg::testing::scratch_dir(name);
}

std::vector<std::size_t> counts(const vg::WorldDef& w) {
    std::vector<std::size_t> c;
    for (const auto& s : vg::resolve(w).species) c.push_back(s.count);
    return c;
}

}  // namespace

// A run file must be a regular, readable file: a folder opens as an empty stream on Linux and used to
// run the built-in defaults.
TEST(RunFile, ARunFileMustBeARegularFile) {
    const auto dir = scratch("folder");
    try {
        vg::app::load_run_file(dir.string(), {});
        FAIL() << "a folder was read as a run file";
    } catch (const UsageError& e) {
        EXPECT_TRUE(mentions(e.what(), dir.string()));
        EXPECT_TRUE(mentions(e.what(), "folder"));
    }
    EXPECT_TRUE(mentions(
        [&] {
            try {
                vg::app::load_run_file((dir / "missing.toml").string(), {});
            } catch (const UsageError& e) {
                return std::string(e.what());
            }
            return std::string();
        }(),
        "no such run file"));
}

// Species names label CSV columns (T_<name>) and observables look species up by them: two species
// may not share a name, whether given or the number an unnamed species is called by.
TEST(RunFile, SpeciesNamesAreDistinctCsvSafeLabels) {
    const std::string two_x =
        "[[species]]\nname = \"x\"\nfraction = 0.5\n[[species]]\nname = \"x\"\nfraction = 0.5\n";
    EXPECT_TRUE(mentions(error_of(two_x), "test.toml:5: key 'species[1].name'"));
    EXPECT_TRUE(mentions(error_of(two_x), "'x'"));
    // name = "2" and an unnamed species[1], which is called "2": the message points at the given name.
    const std::string e =
        error_of("[[species]]\nname = \"2\"\nfraction = 0.5\n[[species]]\nfraction = 0.5\n");
    EXPECT_TRUE(mentions(e, "test.toml:2: key 'species[0].name'"));
    EXPECT_TRUE(mentions(e, "species[1]"));
    EXPECT_TRUE(mentions(error_of("[[species]]\nname = \"a,b\"\n"), "comma"));
    EXPECT_TRUE(mentions(error_of("[[species]]\nname = \"   \"\n"), "blank"));
    EXPECT_TRUE(mentions(error_of("[[species]]\nname = \"all\"\n"), "P_all"));
    EXPECT_TRUE(mentions(error_of("[[species]]\nname = \"a\\nb\"\n"), "control character"));
    EXPECT_TRUE(mentions(
        error_of(
            "[[species]]\nname = \"x\"\nfraction = 0.5\n[[species]]\nname = \"x_err\"\nfraction = 0.5\n"),
        "error columns"));
    EXPECT_TRUE(
        mentions(error_of("[[species]]\nname = \"x\"\n", {"species[0].name=all"}), "--set species[0].name"));
    // Unnamed species are called by their number, as in the outputs.
    const auto run = parse_run_file(
        "[[species]]\nfraction = 0.5\n[[species]]\nname = \"big\"\nfraction = 0.5\n", "t.toml", {});
    EXPECT_EQ(run.world.species[0].name, "1");
    EXPECT_EQ(run.world.species[1].name, "big");
}

// TOML allows inf and nan; a time, window or range that is not finite never ends or makes NaN.
TEST(RunFile, EveryNumberMustBeFinite) {
    for (const char* set :
         {"average.time=inf", "steady.window_time=inf", "steady.max_time=inf", "steady.min_time=inf",
          "average.sample_interval=inf", "observables.pdf_range=inf", "observables.tail_range=[2.0, inf]",
          "restitution.alpha=nan", "box.eta0=nan", "walls.velocity=inf"}) {
        SCOPED_TRACE(set);
        const std::string e = error_of("", {set});
        EXPECT_TRUE(mentions(e, "finite"));
        EXPECT_TRUE(mentions(e, "--set " + std::string(set).substr(0, std::string(set).find('='))));
    }
    EXPECT_TRUE(mentions(error_of("[average]\ntime = inf\n"), "test.toml:2: key 'average.time'"));
}

// --set: spaces around key and value are ignored; an index must be a number (strtol read "x" as 0).
TEST(RunFile, SetOverridesTrimSpacesAndNeedNumericIndices) {
    const auto run = parse_run_file("", "t.toml",
                                    {"box.eta0 = 0.03", " restitution.alpha=  0.8 ", "walls.kind = thermal"});
    EXPECT_DOUBLE_EQ(run.world.eta0, 0.03);
    EXPECT_DOUBLE_EQ(run.world.alpha_all, 0.8);
    EXPECT_EQ(run.world.bottom.kind, vg::WallKind::Thermal);
    for (const char* bad :
         {"species[x].mass=7", "species[].mass=7", "species[-1].mass=7", "species[1x].mass=7"}) {
        SCOPED_TRACE(bad);
        const std::string e = error_of("[[species]]\nmass = 1.0\n", {bad});
        EXPECT_TRUE(mentions(e, "must be a number"));
    }
    EXPECT_TRUE(mentions(error_of("", {" = 3"}), "key=value"));
}

// A box size in the run file wins over eta0 (documented in default.toml), but an eta0 typed on the
// command line was ignored without a word.
TEST(RunFile, SetEta0WithAGivenBoxSizeIsRefused) {
    const char* boxed = "[box]\nlx = 40.0\nly = 40.0\n";
    EXPECT_TRUE(mentions(error_of(boxed, {"box.eta0=0.03"}), "eta0 would be ignored"));
    const auto run = parse_run_file(boxed, "t.toml", {"box.eta0=0.03", "box.lx=0", "box.ly=0"});
    EXPECT_DOUBLE_EQ(run.world.eta0, 0.03);
    EXPECT_EQ(run.world.lx, 0.0);
}

// --n keeps the composition the run file resolves to: A count = 100, B fraction = 0.5 at n = 200 is
// 100 + 100, so --n 400 is 200 + 200 (scaling the counts alone gave 267 + 133).
TEST(RunFile, NScalesTheResolvedComposition) {
    const auto dir = scratch("composition");
    const std::string file = (dir / "mix.toml").string();
    std::ofstream(file) << "[particles]\nn = 200\n[[species]]\nname = \"A\"\ncount = 100\n"
                           "[[species]]\nname = \"B\"\nfraction = 0.5\n";
    EXPECT_EQ(counts(vg::app::load_run_file(file, {}).world), (std::vector<std::size_t>{100, 100}));
    vg::app::RunOptions o;
    o.run_file = file;
    o.n = 400;
    EXPECT_EQ(counts(vg::app::load_with_flags(o).world), (std::vector<std::size_t>{200, 200}));
    o.n = 50;
    EXPECT_EQ(counts(vg::app::load_with_flags(o).world), (std::vector<std::size_t>{25, 25}));
    // Counts only (n ignored by the file): 30 + 10 scaled to 80 is 60 + 20.
    std::ofstream(file) << "[[species]]\ncount = 30\n[[species]]\ncount = 10\n";
    o.n = 80;
    EXPECT_EQ(counts(vg::app::load_with_flags(o).world), (std::vector<std::size_t>{60, 20}));
    // Fractions only: the shares, whatever the file's n.
    std::ofstream(file) << "[particles]\nn = 7\n[[species]]\nfraction = 0.25\n[[species]]\nfraction = 0.75\n";
    o.n = 400;
    EXPECT_EQ(counts(vg::app::load_with_flags(o).world), (std::vector<std::size_t>{100, 300}));
    // Too few disks for a species: the message names --n.
    o.n = 1;
    try {
        vg::app::load_with_flags(o);
        FAIL() << "a species with no disk was accepted";
    } catch (const UsageError& e) {
        EXPECT_TRUE(mentions(e.what(), "--n 1"));
    }
}

// Elastic disks between walls that only give energy have no steady state: the energy grows without
// bound and `vibrogas run` never ends. Refused for run (not for render, which runs a fixed time).
TEST(RunFile, RunRefusesAGasWithASourceOfEnergyAndNoSink) {
    const std::string e = error_with("[restitution]\nalpha = 1.0\n", for_run());
    EXPECT_TRUE(mentions(e, "test.toml:2: key 'restitution.alpha'"));
    EXPECT_TRUE(mentions(e, "steady state"));
    EXPECT_TRUE(mentions(e, "lower alpha"));
    EXPECT_TRUE(mentions(e, "thermal"));
    EXPECT_EQ(error_of("[restitution]\nalpha = 1.0\n"), "") << "render may show a gas heating up";
    // Sources without a sink: one sinusoidal wall; white-noise driving; perfectly rough elastic disks.
    EXPECT_NE(
        error_with(
            "[restitution]\nalpha = 1.0\n[walls]\nkind = \"elastic\"\n[walls.top]\nkind = \"sinusoidal\"\n"
            "amplitude = 0.1\nfrequency = 1.0\n",
            for_run()),
        "");
    EXPECT_NE(
        error_with(
            "[restitution]\nalpha = [[1.0, 1.0], [1.0, 1.0]]\n[[species]]\nfraction = 0.5\n[[species]]\n"
            "fraction = 0.5\n",
            for_run()),
        "");
    EXPECT_NE(
        error_with(
            "[restitution]\nalpha = 1.0\n[walls]\nkind = \"periodic\"\n[driving]\nkind = \"white_noise\"\n",
            for_run()),
        "");
    EXPECT_NE(error_with("[restitution]\nalpha = 1.0\nalpha_t = 1.0\n", for_run()), "");
    EXPECT_TRUE(mentions(error_with("", for_run(), {"restitution.alpha=1"}), "--set restitution.alpha"));
    // A sink, or no source: accepted.
    EXPECT_EQ(error_with("[restitution]\nalpha = 1.0\n[walls.top]\nkind = \"thermal\"\n", for_run()), "");
    EXPECT_EQ(error_with("[restitution]\nalpha = 1.0\nalpha_t = 0.0\n", for_run()), "")
        << "rough disks dissipate";
    EXPECT_EQ(error_with("[restitution]\nalpha = 1.0\n[walls]\nkind = \"elastic\"\n", for_run()), "")
        << "conserved";
    EXPECT_EQ(error_with("[restitution]\nalpha = 0.99\n", for_run()), "");
    EXPECT_EQ(error_with("", for_run()), "") << "the default gas (alpha = 0.9) has a steady state";
}

// Number fractions that do not add up were renormalised without a word (0.5 + 0.3 became 5/8 and
// 3/8). Refused with the sum and what to change, --n included (it rescales after reading); beside
// counts, the fractions may be of n (adding up to what the counts leave) or shares of the rest (1).
TEST(RunFile, FractionsThatDoNotAddUpAreRefusedWithTheirSum) {
    const std::string two =
        "[particles]\nn = 200\n[[species]]\nfraction = 0.5\n[[species]]\nfraction = 0.3\n";
    const std::string e = error_of(two);
    EXPECT_TRUE(mentions(e, "test.toml:6: key 'species[1].fraction'"));
    EXPECT_TRUE(mentions(e, "add up to 0.8"));
    EXPECT_TRUE(mentions(e, "not 1"));
    vg::app::LoadOptions scaled;
    scaled.n_total = 1000;
    EXPECT_TRUE(mentions(error_with(two, scaled), "add up to 0.8"));
    EXPECT_TRUE(mentions(error_of("[[species]]\nfraction = 0.4\n"), "add up to 0.4"));
    // Within the tolerance: thirds as decimals.
    EXPECT_EQ(counts(parse_run_file("[particles]\nn = 300\n[[species]]\nfraction = 0.3333333333333\n"
                                    "[[species]]\nfraction = 0.6666666666667\n",
                                    "t.toml", {})
                         .world),
              (std::vector<std::size_t>{100, 200}));
    // Beside a count: of n (0.25 + 0.25 of 200 beside 100), or shares of the 100 left (0.5 + 0.5).
    const std::string a100 = "[particles]\nn = 200\n[[species]]\ncount = 100\n";
    for (const char* f : {"0.25", "0.5"}) {
        const auto run = parse_run_file(
            a100 + "[[species]]\nfraction = " + f + "\n[[species]]\nfraction = " + f + "\n", "t.toml", {});
        EXPECT_EQ(counts(run.world), (std::vector<std::size_t>{100, 50, 50})) << f;
    }
    const std::string mixed = error_of(a100 + "[[species]]\nfraction = 0.3\n");
    EXPECT_TRUE(mentions(mixed, "add up to 0.3"));
    EXPECT_TRUE(mentions(mixed, "make them add up to 0.5 (fractions of n_total) or 1"));
}
