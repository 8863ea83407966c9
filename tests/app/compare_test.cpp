// `vibrogas compare` on run folders: the statistics against their laws, agreement of seeds at the
// promised false-alarm rate, a real difference (alpha 0.9 against 0.8) found and named, bad input.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "app/cli_errors.hpp"
#include "app/compare/compare_command.hpp"
#include "app/compare/compare_report.hpp"
#include "app/compare/run_comparison.hpp"
#include "app/compare/run_folder.hpp"
#include "app/compare/statistics.hpp"
#include "app/run/command.hpp"
#include "app/run_file/run_file.hpp"
#include "tests/support/scratch_dir.hpp"

namespace fs = std::filesystem;
using namespace vg::app;
using namespace vg::app::compare;

namespace {

// Tiny runs (N = 100, averaging time 300 by default): 40 of them take a few seconds.
fs::path tiny_run(const fs::path& dir, std::uint64_t seed, double alpha, int n = 100, double time = 300.0) {
    const std::string text = "seed = " + std::to_string(seed) + R"(
[box]
eta0 = 0.04
[particles]
n = )" + std::to_string(n) + R"(
[restitution]
alpha = )" + std::to_string(alpha) +
                             R"(
[steady]
window_time = 100.0
tolerance = 0.1
max_time = 3000.0
[average]
time = )" + std::to_string(time) +
                             R"(
blocks = 10
[observables]
bins = 20
[output]
progress = "none"
)";
    const fs::path out = dir / ("seed" + std::to_string(seed) + "_alpha" + std::to_string(alpha));
    fs::create_directories(out / "distributions");
    execute_run(parse_run_file(text, "tiny.toml", {}), out.string(), nullptr, false);
    return out;
}

// The 40 seeds, made once for the suite.
class CompareRuns : public ::testing::Test {
  protected:
    static void SetUpTestSuite() {
        dir_ = new fs::path(vg::testing::scratch_dir("compare_runs"));
        runs_ = new std::vector<fs::path>();
        for (std::uint64_t s = 1; s <= 40; ++s) runs_->push_back(tiny_run(*dir_, s, 0.9));
    }
    static void TearDownTestSuite() {
        fs::remove_all(*dir_);
        delete runs_;
        delete dir_;
    }
    static RunComparison compare_pair(const fs::path& a, const fs::path& b, double sigmas) {
        CompareSettings s;
        s.tolerance_sigmas = sigmas;
        return compare_runs({read_run_folder(a), read_run_folder(b)}, s);
    }
    static fs::path* dir_;
    static std::vector<fs::path>* runs_;
};
fs::path* CompareRuns::dir_ = nullptr;
std::vector<fs::path>* CompareRuns::runs_ = nullptr;

}  // namespace

TEST(CompareStatistics, TailsAreThoseOfTheNormalAndStudentDistributions) {
    EXPECT_NEAR(two_sided_p(1.959963985, kExactErrors), 0.05, 1e-9);
    EXPECT_NEAR(two_sided_p(3.0, kExactErrors), 0.0026997960632601, 1e-12);
    // Student t, 9 dof: the 97.5% quantile is 2.262157163.
    EXPECT_NEAR(two_sided_p(2.262157163, 9.0), 0.05, 1e-8);
    // Chi-square, 10 dof: P(X >= 18.307038) = 0.05.
    EXPECT_NEAR(chi_square_upper(18.30703805, 10.0), 0.05, 1e-8);
    // Welch-Satterthwaite: two equal errors from 9 dof each give 18.
    EXPECT_NEAR(welch_dof(0.3, 9.0, 0.3, 9.0), 18.0, 1e-12);
    EXPECT_NEAR(sidak(sidak_level(0.0027, 57.0), 57.0), 0.0027, 1e-12);
    EXPECT_NEAR(level_of_sigmas(3.0), 0.0026997960632601, 1e-12);
}

TEST(CompareStatistics, PointsWithoutAValueOrErrorAreSkippedNotCounted) {
    const double nan = std::nan("");
    const Series a{{1.0, nan, 2.0, 0.0}, {0.1, 0.1, 0.1, 0.0}, kExactErrors};
    const Series b{{1.3, 5.0, 2.0, 0.0}, {0.4, 0.1, nan, 0.0}, kExactErrors};
    const Deviation d = deviation(a, b);
    EXPECT_EQ(d.compared, 1u);  // nan value, nan error, both empty: skipped
    EXPECT_NEAR(d.z[0], -0.3 / std::hypot(0.1, 0.4), 1e-12);
    EXPECT_TRUE(std::isnan(d.z[1]) && std::isnan(d.z[2]) && std::isnan(d.z[3]));
    EXPECT_NEAR(d.p_value, two_sided_p(d.z[0], kExactErrors), 1e-12);
    // The error scale divides z.
    EXPECT_NEAR(deviation(a, b, 2.0).z[0], 0.5 * d.z[0], 1e-12);
}

// The rule's promise: runs that differ only by their seed are called different at most at the
// family-wise level. Checked at 5% (--tolerance 1.96), where 20 pairs make the count meaningful:
// Binomial(20, 0.05) gives k >= 5 with probability 0.26%, so k <= 4 is the acceptance bound (the
// rule is conservative: correlated comparisons only lower the rate). Measured: 1 of 20 below 5%,
// 0 of 20 beyond the default 3 sigma. The seeds are fixed, so the count is the same on every run.
TEST_F(CompareRuns, TwentySeedPairsAgreeAtTheFalseAlarmRateTheToleranceGives) {
    int alarms_5pc = 0, alarms_3sigma = 0;
    for (std::size_t k = 0; k + 1 < runs_->size(); k += 2) {
        const RunComparison c = compare_pair((*runs_)[k], (*runs_)[k + 1], 1.959963985);
        EXPECT_GT(c.counted, 30u);
        EXPECT_EQ(c.parameters.size(), 1u);  // only the seed differs
        EXPECT_EQ(c.parameters.at(0).key, "seed");
        alarms_5pc += c.differ ? 1 : 0;
        alarms_3sigma += c.overall_p < level_of_sigmas(3.0) ? 1 : 0;
        std::cout << "pair " << k / 2 + 1 << ": overall p " << c.overall_p << " over " << c.counted << "\n";
    }
    EXPECT_LE(alarms_5pc, 4) << "the false-alarm rate is above what --tolerance 1.96 promises";
    EXPECT_LE(alarms_3sigma, 1) << "Binomial(20, 0.0027): k >= 2 has probability 0.14%";
}

TEST_F(CompareRuns, TwoSeedsOfOneRunFileAgreeAndTheCommandExitsZero) {
    const fs::path out = vg::testing::scratch_dir("two_seeds");
    CompareOptions o;
    o.inputs = {(*runs_)[0].string(), (*runs_)[1].string()};
    o.out = out.string();
    o.plots = false;
    EXPECT_EQ(run_compare(o), kExitOk);
    std::ifstream in(out / "compare.json");
    const auto j = nlohmann::json::parse(in);
    EXPECT_EQ(j["verdict"], "agree");
    EXPECT_EQ(j["differing_parameters"][0]["key"], "seed");
    const auto& q = j["quantities"][0];
    for (const char* key : {"name", "max_abs_z", "chi2_per_dof", "p_chi2", "p_value", "points", "counted"})
        EXPECT_TRUE(q.contains(key)) << key;
}

TEST_F(CompareRuns, AlphaPointNineAndPointEightDifferInTAndA) {
    const fs::path dir = vg::testing::scratch_dir("alpha");
    // Longer than the seed pairs' runs: A(y) changes by a few percent only (about 7 sigma at N = 200
    // and t = 2000, 3 sigma at N = 100 and t = 300, where T differs by 25 sigma).
    const fs::path a = tiny_run(dir, 101, 0.9, 200, 6000.0), b = tiny_run(dir, 102, 0.8, 200, 6000.0);
    const RunComparison c = compare_pair(a, b, 3.0);
    EXPECT_TRUE(c.differ);
    ASSERT_FALSE(c.parameters.empty());
    bool alpha_listed = false;
    for (const auto& p : c.parameters) alpha_listed = alpha_listed || p.key == "restitution.alpha";
    EXPECT_TRUE(alpha_listed);
    // T(y) and A(y) among the largest deviations of the profiles: in the rows the table shows.
    std::ostringstream report;
    print_report(c, report);
    const std::string profiles = report.str().substr(0, report.str().find("    distributions"));
    const bool t_found = profiles.find("profiles.csv:T ") != std::string::npos;
    const bool a_found = profiles.find("profiles.csv:A ") != std::string::npos;
    EXPECT_TRUE(t_found) << report.str();
    EXPECT_TRUE(a_found) << report.str();
    EXPECT_NE(report.str().find("restitution.alpha: 0.9 | 0.8"), std::string::npos) << report.str();
    // The command says so with exit status 1.
    CompareOptions o;
    o.inputs = {a.string(), b.string()};
    o.out = (dir / "cmp").string();
    o.plots = false;
    EXPECT_EQ(run_compare(o), kExitRunFailed);
}

TEST(CompareBadInput, FoldersThatAreNotRunsAndMissingFilesAreRefusedByName) {
    const fs::path dir = vg::testing::scratch_dir("bad");
    fs::create_directories(dir / "empty");
    fs::create_directories(dir / "partial");
    std::ofstream(dir / "partial" / "run.json")
        << R"({"parameters": {"seed": 1}, "averaging": {"blocks": 10}})";
    auto message = [&](std::vector<std::string> inputs) -> std::string {
        CompareOptions o;
        o.inputs = std::move(inputs);
        o.out = (dir / "out").string();
        o.plots = false;
        try {
            run_compare(o);
        } catch (const UsageError& e) {
            return e.what();
        }
        return "(accepted)";
    };
    EXPECT_NE(message({(dir / "empty").string(), (dir / "partial").string()}).find("has no run.json"),
              std::string::npos);
    EXPECT_NE(
        message({(dir / "partial").string(), (dir / "partial").string()}).find("profiles.csv is missing"),
        std::string::npos);
    EXPECT_NE(message({(dir / "nowhere").string(), (dir / "partial").string()}).find("neither a run folder"),
              std::string::npos);
    EXPECT_NE(message({(dir / "partial").string()}).find("at least two"), std::string::npos);
    EXPECT_NE(message({(dir / "partial").string(), "a.png"}).find("not a mix"), std::string::npos);
}

TEST(CompareBadInput, TablesOfDifferentGridsAreRefused) {
    const std::string a = "y,T,T_err\n1,2,0.1\n2,2,0.1\n", b = "y,T,T_err\n1,2,0.1\n";
    RunFolder ra, rb;
    ra.path = "A";
    rb.path = "B";
    ra.tables.push_back(parse_table(a, "profiles.csv", "A/profiles.csv"));
    rb.tables.push_back(parse_table(b, "profiles.csv", "B/profiles.csv"));
    try {
        compare_runs({ra, rb}, {});
        ADD_FAILURE() << "accepted";
    } catch (const UsageError& e) {
        EXPECT_NE(std::string(e.what()).find("have 2 and 1 rows"), std::string::npos) << e.what();
    }
    // A damaged row names its line.
    EXPECT_THROW(parse_table("# note\ny,T,T_err\n1,x,0.1\n", "profiles.csv", "A/profiles.csv"), UsageError);
}
