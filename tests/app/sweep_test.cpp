// `vibrogas sweep` in process: the plan (product, zip, seeds, folders), bad input, a 4-point sweep on
// 2 worker threads, a sweep run against the same `vibrogas run`, and the replica merge.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "app/cli_errors.hpp"
#include "app/commands.hpp"
#include "app/preset_search.hpp"
#include "app/run/command.hpp"
#include "app/sweep/plan.hpp"
#include "app/sweep/replica_merge.hpp"
#include "app/sweep/result_table.hpp"
#include "app/sweep/summary_scalars.hpp"
#include "tests/support/scratch_dir.hpp"

namespace fs = std::filesystem;
using namespace vg::app;

namespace {

std::string slurp(const fs::path& p) {
    std::ifstream in(p);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

// A small vibrated gas: reaches its steady state and averages in a fraction of a second.
fs::path small_run_file(const fs::path& dir) {
    const fs::path p = dir / "small.toml";
    std::ofstream(p) << R"(seed = 4
[box]
eta0 = 0.04
[particles]
n = 100
[restitution]
alpha = 0.9
[steady]
window_time = 200.0
tolerance = 0.1
max_time = 2000.0
[average]
time = 1000.0
blocks = 5
[observables]
bins = 8
[output]
progress = "none"
)";
    return p;
}

// The command line through the real CLI, in this process: the exit code, or -2 for bad input (the
// message in *message), as main() maps them.
int sweep(std::vector<std::string> args, std::string* message = nullptr) {
    CLI::App cli;
    int code = 0;
    add_run_command(cli, code);
    add_sweep_command(cli, code);
    args.insert(args.begin(), {"vibrogas", "sweep"});
    std::vector<const char*> argv;
    for (const auto& a : args) argv.push_back(a.c_str());
    try {
        cli.parse(static_cast<int>(argv.size()), argv.data());
    } catch (const UsageError& e) {
        if (message) *message = e.what();
        return -2;
    } catch (const CLI::ParseError& e) {
        if (message) *message = e.what();
        return -2;
    }
    return code;
}

std::vector<std::string> lines(const std::string& text) {
    std::vector<std::string> out;
    std::istringstream in(text);
    for (std::string l; std::getline(in, l);) out.push_back(l);
    return out;
}

}  // namespace

TEST(SweepPlan, TheCartesianProductVariesTheLastKeyFastestAndZipPairsTheLists) {
    const std::vector<VaryAxis> axes = {parse_vary("alpha=0.8,0.9"), parse_vary("n=80, 100")};
    const auto product = sweep_points(axes, false);
    ASSERT_EQ(product.size(), 4u);
    EXPECT_EQ(product[0].folder, "alpha=0.8,n=80");
    EXPECT_EQ(product[1].folder, "alpha=0.8,n=100");
    EXPECT_EQ(product[3].folder, "alpha=0.9,n=100");
    const auto zipped = sweep_points(axes, true);
    ASSERT_EQ(zipped.size(), 2u);
    EXPECT_EQ(zipped[1].folder, "alpha=0.9,n=100");
    // TOML arrays are one value each: the commas inside brackets do not split.
    EXPECT_EQ(parse_vary("restitution.alpha=[[0.9, 0.8], [0.8, 0.7]],0.8").values.size(), 2u);
}

TEST(SweepPlan, ReplicaRRunsWithTheSeedOfItsPointPlusR) {
    const fs::path dir = vg::testing::scratch_dir();
    RunOptions base;
    base.run_file = small_run_file(dir).string();
    const SweepPlan plan =
        plan_sweep(base, {parse_vary("alpha=0.8,0.9"), parse_vary("seed=10,20")}, true, 3, dir);
    ASSERT_EQ(plan.runs.size(), 6u);
    for (const auto& r : plan.runs) {
        const std::uint64_t s = r.point == 0 ? 10 : 20;
        EXPECT_EQ(r.seed, s + static_cast<std::uint64_t>(r.replica));
        EXPECT_EQ(r.run.world.seed, r.seed);
        EXPECT_EQ(r.dir, dir / plan.points[r.point].folder / ("rep" + std::to_string(r.replica)));
    }
    EXPECT_EQ(plan.runs[3].run.world.alpha_all, 0.9);
}

TEST(SweepBadInput, UnknownKeysEmptyListsAndUnequalZipsAreRefusedNamingTheVary) {
    const fs::path dir = vg::testing::scratch_dir();
    const std::string file = small_run_file(dir).string();
    const std::string out = (dir / "out").string();
    struct Case {
        std::vector<std::string> args;
        std::string says;
    };
    const std::vector<Case> cases = {
        {{file, "--out", out, "--vary", "restitution.alhpa=0.8,0.9"}, "--vary restitution.alhpa=0.8"},
        {{file, "--out", out, "--vary", "alpha="}, "empty"},
        {{file, "--out", out, "--vary", "alpha=0.8,,0.9"}, "empty value"},
        {{file, "--out", out, "--vary", "alpha"}, "expected KEY=v1,v2"},
        {{file, "--out", out, "--vary", "alpha=0.8,0.9", "--vary", "n=80,90,100", "--zip"}, "equal lengths"},
        {{file, "--out", out, "--vary", "alpha=0.8,0.8"}, "listed twice"},
        {{file, "--out", out, "--vary", "alpha=0.8,x"}, "'x' is not a number"},
        {{file, "--out", out, "--vary", "alpha=0.8,1.5"}, "--vary alpha=1.5"},
        {{file, "--out", out, "--vary", "alpha=0.8", "--set", "restitution.alpha=0.7"}, "drop one"},
        {{file, "--out", out, "--replicas", "0"}, "--replicas"},
        {{"no_such_preset", "--out", out}, "no preset of that name"},
    };
    for (const auto& c : cases) {
        std::string msg;
        EXPECT_EQ(sweep(c.args, &msg), -2) << c.says;
        EXPECT_NE(msg.find(c.says), std::string::npos) << "message: " << msg;
    }
    EXPECT_FALSE(fs::exists(out + "/sweep.csv")) << "refused before anything ran";
}

TEST(Sweep, FourPointsOnTwoWorkersGiveFourFoldersAndAFourRowSweepCsv) {
    const fs::path dir = vg::testing::scratch_dir();
    const fs::path out = dir / "out";
    ASSERT_EQ(sweep({small_run_file(dir).string(), "--vary", "alpha=0.8,0.9", "--vary", "eta0=0.03,0.04",
                     "--jobs", "2", "--out", out.string()}),
              0);
    for (const char* p :
         {"alpha=0.8,eta0=0.03", "alpha=0.8,eta0=0.04", "alpha=0.9,eta0=0.03", "alpha=0.9,eta0=0.04"}) {
        const auto m = nlohmann::json::parse(slurp(out / p / "rep0" / "run.json"));
        EXPECT_TRUE(m["complete"].get<bool>()) << p;
        EXPECT_EQ(m["seed"].get<int>(), 4) << p;  // the run file's seed, replica 0
    }
    const auto csv = lines(slurp(out / "sweep.csv"));
    ASSERT_EQ(csv.size(), 5u);  // header + 4 points
    EXPECT_TRUE(csv[0].starts_with("point,alpha,eta0,replicas,replicas_ok,seed,status,reason,")) << csv[0];
    EXPECT_NE(csv[0].find(",mid_cell.T,mid_cell.T_err,"), std::string::npos);
    for (std::size_t i = 1; i < csv.size(); ++i)
        EXPECT_NE(csv[i].find(",1,1,4,ok,,"), std::string::npos) << csv[i];
    // Every row has the header's number of cells (the point's name is quoted: it holds a comma).
    const auto cells = [](const std::string& l) {
        std::size_t n = 1;
        bool q = false;
        for (char c : l) {
            if (c == '"') q = !q;
            if (c == ',' && !q) ++n;
        }
        return n;
    };
    for (const auto& l : csv) EXPECT_EQ(cells(l), cells(csv[0]));
}

TEST(Sweep, ARunOfASweepWritesTheFilesOfTheSameVibrogasRunBitForBit) {
    const fs::path dir = vg::testing::scratch_dir();
    const fs::path file = small_run_file(dir);
    ASSERT_EQ(sweep({file.string(), "--vary", "alpha=0.8", "--replicas", "2", "--out", (dir / "s").string()}),
              0);
    RunOptions o;
    o.run_file = file.string();
    o.alpha = 0.8;
    o.seed = 5;  // replica 1: seed 4 + 1
    const RunFile run = load_with_flags(o);
    fs::create_directories(dir / "r" / "distributions");
    ASSERT_TRUE(execute_run(run, (dir / "r").string(), nullptr, false).complete);
    const fs::path rep1 = dir / "s" / "alpha=0.8" / "rep1";
    EXPECT_EQ(slurp(rep1 / "summary.json"), slurp(dir / "r" / "summary.json"));
    // profiles.csv names the run file in its first note; the rest is the same to the bit.
    auto body = [](const std::string& t) { return t.substr(t.find('\n')); };
    EXPECT_EQ(body(slurp(rep1 / "profiles.csv")), body(slurp(dir / "r" / "profiles.csv")));
    EXPECT_EQ(slurp(rep1 / "distributions" / "cx.csv"), slurp(dir / "r" / "distributions" / "cx.csv"));
}

TEST(ReplicaMerge, FourReplicasMergeToTheMeanOfTheRunsWithTheStandardErrorOfTheirSpread) {
    const fs::path dir = vg::testing::scratch_dir();
    const fs::path out = dir / "out";
    ASSERT_EQ(sweep({small_run_file(dir).string(), "--vary", "alpha=0.85", "--replicas", "4", "--jobs", "2",
                     "--out", out.string()}),
              0);
    const fs::path point = out / "alpha=0.85";
    std::vector<ResultTable> reps;
    for (int r = 0; r < 4; ++r)
        reps.push_back(read_result_table(point / ("rep" + std::to_string(r)) / "profiles.csv"));
    const ResultTable merged = read_result_table(point / "merged" / "profiles.csv");
    ASSERT_EQ(merged.x, reps[0].x);
    int checked = 0;
    for (const char* col : {"rho", "T", "Ty", "A", "P_yy_measured"}) {
        std::size_t c = 0;
        while (c < merged.columns.size() && merged.columns[c].name != col) ++c;
        ASSERT_LT(c, merged.columns.size()) << col;
        for (std::size_t k = 0; k < merged.x.size(); ++k) {
            // Mean and s / sqrt(R) with the sample standard deviation s (R - 1 in the denominator).
            double sum = 0.0;
            for (const auto& r : reps) sum += r.columns[c].value[k];
            const double mean = sum / 4.0;
            double ss = 0.0;
            for (const auto& r : reps) ss += std::pow(r.columns[c].value[k] - mean, 2);
            const double sem = std::sqrt(ss / 3.0) / 2.0;
            // The files hold 10 significant digits.
            EXPECT_NEAR(merged.columns[c].value[k], mean, 1e-9 * std::abs(mean) + 1e-300)
                << col << " slice " << k;
            EXPECT_NEAR(merged.columns[c].error[k], sem, 1e-8 * sem + 1e-12 * std::abs(mean))
                << col << " slice " << k;
            EXPECT_GT(sem, 0.0) << "four seeds give four different profiles";
            ++checked;
        }
    }
    EXPECT_EQ(checked, 5 * 8);
    // summary.json and sweep.csv carry the same spread: mid_cell.T over the four runs.
    std::vector<double> t;
    for (int r = 0; r < 4; ++r)
        t.push_back(nlohmann::json::parse(
                        slurp(point / ("rep" + std::to_string(r)) / "summary.json"))["mid_cell"]["T"]["value"]
                        .get<double>());
    const MeanError me = mean_and_error(t);
    const auto s = nlohmann::json::parse(slurp(point / "merged" / "summary.json"));
    EXPECT_DOUBLE_EQ(s["mid_cell"]["T"]["value"].get<double>(), me.mean);
    EXPECT_DOUBLE_EQ(s["mid_cell"]["T"]["error"].get<double>(), me.error);
    EXPECT_EQ(s["replicas"].get<int>(), 4);
    const auto m = nlohmann::json::parse(slurp(point / "merged" / "run.json"));
    EXPECT_EQ(m["seeds"], nlohmann::json({4, 5, 6, 7}));
    const auto csv = lines(slurp(out / "sweep.csv"));
    ASSERT_EQ(csv.size(), 2u);
    EXPECT_NE(csv[1].find(",4,4,4,ok,"), std::string::npos) << csv[1];
}

TEST(MeanAndError, IsTheSampleMeanAndTheStandardErrorOverFiniteValues) {
    const MeanError m = mean_and_error({1.0, 2.0, 3.0, std::nan("")});
    EXPECT_DOUBLE_EQ(m.mean, 2.0);
    EXPECT_DOUBLE_EQ(m.error, 1.0 / std::sqrt(3.0));  // s = 1
    EXPECT_EQ(m.n, 3u);
    EXPECT_TRUE(std::isnan(mean_and_error({1.0}).error));
}

TEST(SummaryScalars, PairsAndErrorSiblingsBecomeOneScalarWithItsError) {
    const auto j = nlohmann::json::parse(
        R"({"mid_cell": {"T": {"value": 2.0, "error": 0.1}}, "fit": {"xi_m": 3.0, "xi_m_error": 0.2, "points": 6},
            "wall": null, "range": [0.4, 0.6], "complete": true})");
    const auto s = summary_scalars(j);
    ASSERT_EQ(s.size(), 4u);  // fit.points, fit.xi_m, mid_cell.T, wall
    EXPECT_EQ(s[0].name, "fit.points");
    EXPECT_TRUE(s[0].error_at.empty());
    EXPECT_EQ(s[1].name, "fit.xi_m");
    EXPECT_EQ(s[1].error, 0.2);
    EXPECT_EQ(s[2].name, "mid_cell.T");
    EXPECT_EQ(s[2].error_at, "/mid_cell/T/error");
    EXPECT_TRUE(std::isnan(s[3].value));
}

TEST(Presets, ANameThatIsNoFileFindsThePresetAndAnUnknownOneListsThem) {
    EXPECT_EQ(fs::path(find_run_file("default")).filename(), "default.toml");
    EXPECT_EQ(find_run_file("assets/presets/default.toml"), "assets/presets/default.toml");
    try {
        find_run_file("defualt");
        FAIL() << "no such preset";
    } catch (const UsageError& e) {
        EXPECT_NE(std::string(e.what()).find("thermal_walls"), std::string::npos) << e.what();
    }
    const auto presets = list_presets();
    std::size_t files = 0;
    for (const auto& e : fs::directory_iterator("assets/presets")) files += e.path().extension() == ".toml";
    EXPECT_EQ(presets.size(), files);
    for (const auto& p : presets) {
        EXPECT_FALSE(p.description.empty()) << p.name << ": the first line of its header comment";
        EXPECT_LT(p.description.size(), 110u) << p.name << ": one line";
    }
}
