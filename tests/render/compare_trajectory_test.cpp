// `vibrogas compare TRAJ_A TRAJ_B --frame K` (app/compare/trajectory_compare.*): two runs of the
// same run file, seed and build are the same bit for bit at every frame (the determinism the
// design promises: same run file + seed + build = same bits); two seeds are reported different
// with the largest displacement; a disk across the periodic seam counts by its minimum image;
// bad input (frame out of range, other N, other box, a mix of inputs) is refused by name (exit 2).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>

#include "app/cli_errors.hpp"
#include "app/compare/compare_command.hpp"
#include "app/compare/trajectory_comparison.hpp"
#include "app/run/command.hpp"
#include "app/run_file/run_file.hpp"
#include "app/trajectory/trajectory_reader.hpp"
#include "render/output/png_io.hpp"
#include "tests/support/scratch_dir.hpp"

namespace fs = std::filesystem;
using namespace vg;
using namespace vg::app;

namespace {

// A small vibrated gas recorded every 1.0 (seed, N and eta0 vary the run).
fs::path recorded_run(const fs::path& dir, const std::string& name, int seed, int n = 60,
                      double eta0 = 0.05) {
    RunFile run =
        parse_run_file("seed = " + std::to_string(seed) + "\n[box]\neta0 = " + std::to_string(eta0) +
                           "\n[particles]\nn = " + std::to_string(n) + R"(
[restitution]
alpha = 0.9
[walls]
kind = "sawtooth"
[steady]
window_time = 10.0
tolerance = 0.5
max_time = 20.0
[average]
time = 20.0
blocks = 2
[observables]
bins = 6
[output]
progress = "none"
)",
                       "small.toml", {});
    run.output.trajectory_every = 1.0;
    const fs::path out = dir / name;
    fs::create_directories(out / "distributions");
    execute_run(run, out.string(), nullptr, false);
    return out / "trajectory.h5";
}

int compare(const std::vector<fs::path>& inputs, const fs::path& out, std::optional<std::uint64_t> frame = {},
            std::string* printed = nullptr) {
    CompareOptions o;
    for (const fs::path& p : inputs) o.inputs.push_back(p.string());
    o.out = out.string();
    o.frame = frame;
    ::testing::internal::CaptureStdout();
    int code = -1;
    try {
        code = run_compare(o);
    } catch (...) {
        ::testing::internal::GetCapturedStdout();
        throw;
    }
    const std::string text = ::testing::internal::GetCapturedStdout();
    if (printed) *printed = text;
    return code;
}

void expect_usage_error(const std::vector<fs::path>& inputs, const fs::path& out,
                        std::optional<std::uint64_t> frame, const std::string& fragment) {
    try {
        compare(inputs, out, frame);
        ADD_FAILURE() << "expected a usage error mentioning '" << fragment << "'";
    } catch (const UsageError& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find(fragment), std::string::npos) << what;
        EXPECT_EQ(what.find('\n'), std::string::npos) << "one line: " << what;
    }
}

TEST(CompareTrajectories, TwoRunsOfTheSameSeedAndBuildAgreeBitForBitAtEveryFrame) {
    const fs::path dir = vg::testing::scratch_dir();
    const fs::path a = recorded_run(dir, "a", 7), b = recorded_run(dir, "b", 7);
    const TrajectoryReader ra(a), rb(b);
    ASSERT_EQ(ra.frames(), rb.frames());
    ASSERT_GT(ra.frames(), 20u);
    for (std::uint64_t k = 0; k < ra.frames(); ++k) {
        const compare::FrameComparison c = compare::compare_frames(ra.frame(k), rb.frame(k));
        ASSERT_TRUE(c.identical) << "frame " << k;
        EXPECT_EQ(c.displacement.value, 0.0);
    }
    EXPECT_FALSE(compare::first_differing_frame(ra, rb).has_value());
    std::string printed;
    EXPECT_EQ(compare(std::vector<fs::path>{a, b}, dir / "cmp", 5, &printed), kExitOk) << printed;
    EXPECT_NE(printed.find("IDENTICAL"), std::string::npos) << printed;
    const render::Image picture = render::read_png((dir / "cmp" / "frame_5.png").string());
    EXPECT_EQ(picture.width, 1600);  // A and B side by side
    EXPECT_EQ(picture.height, 760);
}

TEST(CompareTrajectories, TwoSeedsAreReportedDifferentWithTheirLargestDisplacement) {
    const fs::path dir = vg::testing::scratch_dir();
    const fs::path a = recorded_run(dir, "a", 7), b = recorded_run(dir, "b", 8);
    std::string printed;
    EXPECT_EQ(compare(std::vector<fs::path>{a, b}, dir / "cmp", 10, &printed), kExitRunFailed);
    EXPECT_NE(printed.find("DIFFER"), std::string::npos) << printed;
    EXPECT_NE(printed.find("first frame that differs: 0"), std::string::npos) << printed;
    const TrajectoryReader ra(a), rb(b);
    const compare::FrameComparison c = compare::compare_frames(ra.frame(10), rb.frame(10));
    EXPECT_FALSE(c.identical);
    EXPECT_GT(c.displacement.value, 0.0);
    EXPECT_LE(c.displacement.value, std::hypot(ra.frame(0).lx / 2, ra.frame(0).ly)) << "minimum image in x";
    EXPECT_NE(printed.find(std::to_string(c.displacement.disk)), std::string::npos) << printed;
    EXPECT_TRUE(fs::is_regular_file(dir / "cmp" / "frame_10.png"));
}

// |x_B - x_A| across periodic x is the short way round: 0.2, not lx - 0.2.
TEST(CompareTrajectories, ADiskAcrossThePeriodicSeamIsDisplacedByItsMinimumImage) {
    EXPECT_NEAR(compare::minimum_image(9.8, 10.0), -0.2, 1e-12);
    EXPECT_NEAR(compare::minimum_image(-9.8, 10.0), 0.2, 1e-12);
    EXPECT_DOUBLE_EQ(compare::minimum_image(3.0, 10.0), 3.0);
    Snapshot a;
    a.lx = 10.0;
    a.ly = 10.0;
    a.species = {SpeciesInfo{}};
    a.position = {{0.1, 5.0}, {4.0, 4.0}};
    a.velocity = {{1.0, 0.0}, {0.0, 1.0}};
    a.omega = {0.0, 0.0};
    a.species_of = {0, 0};
    Snapshot b = a;
    b.position[0] = {9.9, 5.0};  // across the seam: 0.2 away
    b.velocity[1] = {0.0, -1.0};
    const compare::FrameComparison c = compare::compare_frames(a, b);
    EXPECT_NEAR(c.displacement.value, 0.2, 1e-12);
    EXPECT_EQ(c.displacement.disk, 0u);
    EXPECT_DOUBLE_EQ(c.velocity.value, 2.0);
    EXPECT_EQ(c.velocity.disk, 1u);
    EXPECT_EQ(c.disks_differing, 2u);
    EXPECT_FALSE(c.identical);
    EXPECT_TRUE(compare::frames_agree(c, 2.0));
    EXPECT_FALSE(compare::frames_agree(c, 1.0));
    // Between walls y is not periodic: 5.5 apart in y is 5.5; in a periodic box it is 4.5.
    Snapshot c_a = a, c_b = a;
    c_b.position[1] = {4.0, 4.0 + 5.5};
    EXPECT_NEAR(compare::compare_frames(c_a, c_b).displacement.value, 5.5, 1e-12);
    c_a.bottom = c_a.top = c_b.bottom = c_b.top = WallKind::Periodic;
    EXPECT_NEAR(compare::compare_frames(c_a, c_b).displacement.value, 4.5, 1e-12);
}

TEST(CompareTrajectories, FramesOutOfRangeOtherDisksOrBoxesAndMixedInputsAreRefusedByName) {
    const fs::path dir = vg::testing::scratch_dir();
    const fs::path a = recorded_run(dir, "a", 7);
    const std::uint64_t frames = TrajectoryReader(a).frames();
    expect_usage_error({a, a}, dir / "cmp", frames, "--frame " + std::to_string(frames) + " is beyond");
    expect_usage_error({a, recorded_run(dir, "n", 7, 50)}, dir / "cmp", {},
                       "different numbers of disks (60 and 50)");
    expect_usage_error({a, recorded_run(dir, "box", 7, 60, 0.08)}, dir / "cmp", {}, "the boxes differ");
    expect_usage_error({a, dir / "missing.h5"}, dir / "cmp", {}, "does not exist");
    expect_usage_error({a, dir / "a"}, dir / "cmp", {}, "not a mix");
    expect_usage_error({a}, dir / "cmp", {}, "exactly two trajectories");
    expect_usage_error({dir / "a", dir / "a"}, dir / "cmp", 3, "--frame is for trajectories");
}

}  // namespace
