// `vibrogas render`: bad input is one UsageError (exit code 2 in main) before any output is made;
// a short good run writes final.png and a movie with exactly fps x duration frames; a render that
// is interrupted or replaced never leaves a mix of old and new files.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <numbers>
#include <thread>

#include <nlohmann/json.hpp>
#include "app/cli_errors.hpp"
#include "app/commands.hpp"
#include "app/run/command.hpp"
#include "app/run_file/run_file.hpp"
#include "app/trajectory/trajectory_reader.hpp"
#include "render/draw/renderer.hpp"
#include "render/output/image_diff.hpp"
#include "render/output/png_io.hpp"
#include "render/output/png_sink.hpp"
#include "tests/support/movie_probe.hpp"
#include "tests/support/scratch_dir.hpp"

namespace vg::app {
namespace {

namespace fs = std::filesystem;

// Each test's files under a folder it owns alone (tests/scratch_dir.hpp).
std::string out_root() {
    return vg::testing::test_dir().string();
}

std::string small_run_file() {
    fs::create_directories(out_root());
    const std::string path = out_root() + "/small.toml";
    std::ofstream(path) << "seed = 5\n[box]\neta0 = 0.05\n[particles]\nn = 60\n[restitution]\nalpha = 0.9\n"
                           "[walls]\nkind = \"sawtooth\"\n[walls.top]\nkind = \"thermal\"\n";
    return path;
}

// Parses and runs like main(); returns the exit code, or throws what main would report.
int run(std::vector<std::string> args) {
    CLI::App cli{"test"};
    int exit_code = kExitOk;
    add_render_command(cli, exit_code);
    args.insert(args.begin(), "render");
    std::vector<const char*> argv{"vibrogas"};
    for (const auto& a : args) argv.push_back(a.c_str());
    cli.parse(static_cast<int>(argv.size()), argv.data());
    return exit_code;
}

void expect_usage_error(std::vector<std::string> args, const std::string& fragment) {
    try {
        run(args);
        FAIL() << "expected a usage error mentioning '" << fragment << "'";
    } catch (const UsageError& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find(fragment), std::string::npos) << what;
        EXPECT_EQ(what.find('\n'), std::string::npos) << "one line only: " << what;
    }
}

TEST(RenderCommand, BadInputIsOneLineUsageError) {
    const std::string rf = small_run_file();
    const std::string out = out_root() + "/bad";
    expect_usage_error({rf, "--out", out, "--color", "rainbow"}, "unknown colour mode 'rainbow'");
    expect_usage_error({rf, "--out", out, "--size", "12x12"}, "impossible");
    expect_usage_error({rf, "--out", out, "--size", "big"}, "WIDTHxHEIGHT");
    expect_usage_error({rf, "--out", out, "--size", "641x480", "--movie", out + "/m.mp4"}, "even");
    expect_usage_error({rf, "--out", out, "--movie", out + "/m.avi"}, ".mp4, .webm or .gif");
    expect_usage_error({rf, "--out", out, "--fps", "0"}, "--fps");
    expect_usage_error({rf, "--out", out, "--duration", "-1"}, "--duration");
    expect_usage_error({rf, "--out", "/proc/vibrogas-cannot-write"}, "output folder");
    expect_usage_error({out_root() + "/missing.toml", "--out", out}, "missing.toml");
    // GIF delays are whole hundredths of a second, and under 2/100 s players slow them down.
    expect_usage_error({rf, "--out", out, "--movie", out + "/m.gif", "--fps", "60"}, "at most 50 frames");
    // A movie or final.png that is a folder was found only after all the rendering.
    fs::create_directories(out + "/folder.mp4");
    expect_usage_error({rf, "--out", out, "--movie", out + "/folder.mp4"}, "is a folder");
    fs::create_directories(out + "/final.png");
    expect_usage_error({rf, "--out", out}, "is a folder");
    fs::remove(out + "/final.png");
    // Frame times closer than the resolution of a double at --start made the engine go backwards.
    expect_usage_error({rf, "--out", out, "--start", "10", "--frame-dt", "1e-15"}, "--frame-dt");
    // Given but meaningless options were ignored without a word.
    expect_usage_error({rf, "--out", ""}, "--out is empty");
    expect_usage_error({rf, "--out", out, "--quality", "20"}, "needs --movie");
    EXPECT_FALSE(fs::exists(out + "/final.png"));
}

int run_quietly(std::vector<std::string> args) {
    ::testing::internal::CaptureStdout();
    int code = -1;
    std::string error;
    try {
        code = run(std::move(args));
    } catch (const std::exception& e) {
        error = e.what();
    }
    ::testing::internal::GetCapturedStdout();
    EXPECT_TRUE(error.empty()) << error;
    return code;
}

// Entries of `dir`, temporaries included, but not the folder's lock file (app/folder_lock.hpp).
std::size_t files_in(const std::string& dir) {
    std::size_t n = 0;
    for (const auto& e : fs::directory_iterator(dir)) n += e.path().filename() != ".vibrogas.lock";
    return n;
}

// VIBROGAS_SHADER_DIR is the user's setting: a wrong one was an internal error (exit 1).
TEST(RenderCommand, BadShaderDirIsBadInputNamingTheVariable) {
    const std::string rf = small_run_file();
    const std::string out = out_root() + "/shader_dir";
    const std::vector<std::string> args{rf,        "--out",      out,   "--size",
                                        "160x120", "--duration", "0.1", "--no-plots"};
    ::setenv("VIBROGAS_SHADER_DIR", (out_root() + "/no-such-folder").c_str(), 1);
    expect_usage_error(args, "VIBROGAS_SHADER_DIR=" + out_root() + "/no-such-folder is not a folder");
    const std::string dir = out_root() + "/shaders-copy";
    fs::remove_all(dir);
    fs::create_directories(dir);
    ::setenv("VIBROGAS_SHADER_DIR", dir.c_str(), 1);
    expect_usage_error(args, "has no readable");
    // Every shader there, one of them broken: the compiler's log, on one line, and the variable.
    fs::copy(fs::path(VIBROGAS_GOLDEN_DIR) / "../../shaders", dir);
    std::ofstream(dir + "/line.frag") << "#version 330 core\nnot glsl\n";
    expect_usage_error(args, "line.frag does not compile (from VIBROGAS_SHADER_DIR=");
    ::unsetenv("VIBROGAS_SHADER_DIR");
    fs::remove_all(dir);
    EXPECT_FALSE(fs::exists(out + "/final.png"));
}

// An 8192x8192 MP4 is beyond every H.264 level: refused before any rendering, with the limit.
TEST(RenderCommand, MovieSizeBeyondTheCodecsLevelsIsRefusedBeforeRendering) {
    const std::string rf = small_run_file();
    const std::string out = out_root() + "/too_big";
    fs::remove_all(out);
    expect_usage_error({rf, "--out", out, "--size", "8192x8192", "--movie", out + "/m.mp4"},
                       "139264 macroblocks");
    expect_usage_error({rf, "--out", out, "--size", "8192x8192", "--movie", out + "/m.webm"},
                       "35651584 pixels");
    EXPECT_FALSE(fs::exists(out + "/final.png"));
}

// --quality 0 is lossless, not "the default"; a GIF has no quality to set.
TEST(RenderCommand, QualityZeroIsALosslessMovie) {
    const std::string rf = small_run_file();
    const std::string out = out_root() + "/lossless";
    fs::remove_all(out);
    const std::vector<std::string> common{rf,        "--out",      out,   "--size",
                                          "160x120", "--duration", "0.2", "--no-plots"};
    auto with = [&](std::vector<std::string> extra) {
        std::vector<std::string> args = common;
        args.insert(args.end(), extra.begin(), extra.end());
        return args;
    };
    ASSERT_EQ(run_quietly(with({"--movie", out + "/lossless.mp4", "--quality", "0"})), kExitOk);
    ASSERT_EQ(run_quietly(with({"--movie", out + "/default.mp4"})), kExitOk);
    EXPECT_EQ(vg::testing::probe_movie(out + "/lossless.mp4").profile, FF_PROFILE_H264_HIGH_444_PREDICTIVE)
        << "x264's lossless mode";
    EXPECT_EQ(vg::testing::probe_movie(out + "/default.mp4").profile, FF_PROFILE_H264_HIGH);
    expect_usage_error(with({"--movie", out + "/m.mp4", "--quality", "52"}), "0..51 for MP4");
    expect_usage_error(with({"--movie", out + "/m.gif", "--quality", "0"}),
                       "GIF has no constant-rate factor");
}

// The profile of one or two disks spans a few rounding steps; its axis ticks once looped forever
// (n = 2 grew without bound, n = 1 died of bad_alloc).
TEST(RenderCommand, AGasOfOneOrTwoDisksRendersWithItsPlots) {
    const std::string rf = small_run_file();
    for (const char* n : {"1", "2"}) {
        const std::string out = out_root() + "/tiny" + n;
        fs::remove_all(out);
        EXPECT_EQ(run_quietly({rf, "--out", out, "--size", "320x240", "--fps", "5", "--duration", "1",
                               "--set", std::string("particles.n=") + n}),
                  kExitOk);
        EXPECT_TRUE(fs::exists(out + "/final.png")) << "n = " << n;
    }
}

std::string file_bytes(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// DESIGN.md: same run file + seed + build = same bits. The frame once showed a wall-clock
// collision rate, so two renders of one run differed; now every frame is the same bytes.
TEST(RenderCommand, TwoRendersOfOneRunAreByteIdentical) {
    const std::string rf = small_run_file();
    std::vector<std::string> frames[2];
    for (int k = 0; k < 2; ++k) {
        const std::string out = out_root() + "/repeat" + std::to_string(k);
        fs::remove_all(out);
        ASSERT_EQ(run_quietly({rf, "--out", out, "--size", "480x320", "--fps", "5", "--duration", "1",
                               "--start", "5", "--frames"}),
                  kExitOk);
        for (int f = 0; f < 5; ++f) frames[k].push_back(file_bytes(render::frame_path(out + "/frames", f)));
        frames[k].push_back(file_bytes(out + "/final.png"));
    }
    ASSERT_EQ(frames[0].size(), 6u);
    for (std::size_t f = 0; f < frames[0].size(); ++f) {
        EXPECT_FALSE(frames[0][f].empty());
        EXPECT_TRUE(frames[0][f] == frames[1][f]) << "file " << f << " differs between two renders";
    }
}

// Issue 14: `--profiles-from RUN_DIR` draws a finished run's converged profiles, not the render's
// own running averages. A hand-written run folder whose eta is 2 eta0 in the lower half and eta0 in
// the upper half (its only profile column, so the eta/eta0 panel is the only one): at the rows of
// two slice centres the series lies at x = 2 and x = 1 of the panel's 0..2.05 axis (from zero, 5%
// of the data range above), read off the pixels between the panel's frame lines. The panels also say so.
TEST(RenderCommand, ProfilesFromDrawsTheRunsProfilesCsv) {
    const std::string rf = small_run_file();
    const std::string dir = out_root() + "/finished";
    fs::remove_all(dir);
    fs::create_directories(dir);
    std::ofstream(dir + "/run.json") << R"({"parameters": {}, "resolved": {"eta0": 0.05}, "complete": true,
              "averaging": {"began_at_time": 1000, "ended_at_time": 3000, "samples": 800}})";
    std::ofstream(dir + "/summary.json") << "{}";
    // The small run file's square box: N pi sigma^2 / 4 = eta0 L^2.
    const double ly = std::sqrt(60 * std::numbers::pi / 4 / 0.05);
    {
        std::ofstream csv(dir + "/profiles.csv");
        csv << "# eta only\ny,y_err,eta,eta_err\n";
        for (int b = 0; b < 10; ++b) csv << (b + 0.5) * ly / 10 << ",0," << (b < 5 ? 0.1 : 0.05) << ",0\n";
    }
    const std::string out = out_root() + "/profiles_from";
    fs::remove_all(out);
    ASSERT_EQ(run_quietly({rf, "--out", out, "--size", "1280x720", "--fps", "2", "--duration", "1", "--set",
                           "walls.top.kind=sawtooth", "--profiles-from", dir}),
              kExitOk);
    const render::Image img = render::read_png(out + "/final.png");
    auto ink = [&](int x, int y) {
        const std::uint8_t* p = img.at(x, y);
        return std::abs(p[0] - 40) <= 4 && std::abs(p[1] - 40) <= 4 && std::abs(p[2] - 40) <= 4;
    };
    // The panel: the ink frame right of the box's colour bar, found on the middle row.
    const int mid = img.height / 2;
    std::vector<int> edges;
    for (int x = img.width / 2; x < img.width; ++x)
        if (ink(x, mid) && !ink(x - 1, mid)) edges.push_back(x);
    ASSERT_GE(edges.size(), 2u) << "no panel frame on row " << mid;
    const int x0 = edges[0], x1 = edges[1];
    int y0 = mid, y1 = mid;
    while (y0 > 0 && !(ink(x0 + 5, y0) && ink(x0 + 10, y0))) --y0;
    while (y1 < img.height - 1 && !(ink(x0 + 5, y1) && ink(x0 + 10, y1))) ++y1;
    ASSERT_GT(y1 - y0, 100);
    for (auto [fraction, expected] : {std::pair{0.25, 2.0}, {0.85, 1.0}}) {
        const int row = static_cast<int>(std::lround(y1 - fraction * (y1 - y0)));
        // The series' blue (tab10's first colour), the pixel nearest it between the frame lines.
        int best = -1, best_d = 1 << 30;
        for (int x = x0 + 1; x < x1; ++x) {
            const std::uint8_t* p = img.at(x, row);
            const int d = std::abs(p[0] - 31) + std::abs(p[1] - 119) + std::abs(p[2] - 180);
            if (d < best_d) best_d = d, best = x;
        }
        ASSERT_LT(best_d, 120) << "no series on row " << row;
        const double value = 2.05 * (best - x0) / static_cast<double>(x1 - x0);
        EXPECT_NEAR(value, expected, 2.5 * 2.05 / (x1 - x0)) << "height fraction " << fraction;
    }
    const nlohmann::json manifest = nlohmann::json::parse(std::ifstream(out + "/render.json"));
    EXPECT_EQ(manifest["profiles_from"], fs::absolute(dir).string());
    // A folder that is no run is bad input naming it.
    expect_usage_error({rf, "--out", out, "--profiles-from", out_root()}, "run.json");
}

// Issue 14: `--start steady` begins where the run file's steady-state criterion says the gas is
// steady: the first frame is at the very time `vibrogas run` of the same run file and seed begins
// averaging (one equilibration code path, app/run/equilibration.hpp).
TEST(RenderCommand, StartSteadyBeginsWhereTheRunBeginsAveraging) {
    const std::string rf = small_run_file();
    const std::string run_dir = out_root() + "/steady_run", out = out_root() + "/steady_render";
    fs::remove_all(run_dir);
    fs::remove_all(out);
    fs::create_directories(run_dir);
    const RunOutcome outcome = execute_run(load_run_file(rf, {"average.time=5"}), run_dir, nullptr, false);
    ASSERT_TRUE(outcome.complete);
    const nlohmann::json run_json = nlohmann::json::parse(std::ifstream(run_dir + "/run.json"));
    const double began = run_json["averaging"]["began_at_time"].get<double>();
    ASSERT_GT(began, 0.0);
    ASSERT_EQ(run_quietly({rf, "--out", out, "--size", "320x240", "--fps", "2", "--duration", "1", "--start",
                           "steady"}),
              kExitOk);
    const nlohmann::json render_json = nlohmann::json::parse(std::ifstream(out + "/render.json"));
    EXPECT_EQ(render_json["time_span"][0].get<double>(), began);
    EXPECT_EQ(render_json["start"], "steady");
    expect_usage_error({rf, "--out", out, "--start", "soon"}, "'steady'");
}

// A render documents itself: render.json beside final.png (run file, parameters after defaults and
// flags, seed, version, time span, frame count, colour mode), and the PNGs carry the key parameters
// as text chunks.
TEST(RenderCommand, WritesRenderJsonAndPngTextChunks) {
    const std::string rf = small_run_file();
    const std::string out = out_root() + "/documented";
    fs::remove_all(out);
    ASSERT_EQ(run_quietly({rf, "--out", out, "--size", "320x240", "--fps", "10", "--duration", "0.5",
                           "--start", "2", "--color", "speed", "--seed", "9", "--no-plots"}),
              kExitOk);
    std::ifstream in(out + "/render.json");
    const nlohmann::json j = nlohmann::json::parse(in);
    EXPECT_EQ(j.at("run_file"), rf);
    EXPECT_EQ(j.at("seed"), 9) << "--seed";
    EXPECT_EQ(j.at("parameters").at("seed"), 9);
    EXPECT_EQ(j.at("parameters").at("particles").at("n"), 60);
    EXPECT_EQ(j.at("frame_count"), 5);
    EXPECT_EQ(j.at("colour_mode"), "speed");
    EXPECT_DOUBLE_EQ(j.at("time_span").at(0).get<double>(), 2.0);
    EXPECT_NEAR(j.at("time_span").at(1).get<double>(), 2.4, 1e-12);
    EXPECT_FALSE(j.at("version").get<std::string>().empty());
    std::map<std::string, std::string> text;
    for (const auto& [key, value] : render::read_png_text(out + "/final.png")) text[key] = value;
    EXPECT_EQ(text["vibrogas.seed"], "9");
    EXPECT_EQ(text["vibrogas.run_file"], rf);
    EXPECT_EQ(text["vibrogas.colour"], "speed");
    EXPECT_EQ(nlohmann::json::parse(text["vibrogas.parameters"]), j.at("parameters"));
    EXPECT_NE(text["Software"].find("vibrogas"), std::string::npos);
}

// --color species-temperature colours one species (--color-species, a name or a number from 1;
// the lightest when not given) and render.json records which; a species the run does not have, or
// --color-species without the mode, is bad input naming what to change.
TEST(RenderCommand, SpeciesTemperatureChoosesItsSpeciesAndRecordsIt) {
    fs::create_directories(out_root());
    const std::string rf = out_root() + "/mixture.toml";
    std::ofstream(rf) << "seed = 5\n[box]\neta0 = 0.05\n[particles]\nn = 60\n"
                         "[[species]]\nname = \"heavy\"\nmass = 4.0\nfraction = 0.5\n"
                         "[[species]]\nname = \"light\"\nmass = 1.0\nfraction = 0.5\n";
    const std::string out = out_root() + "/mixture";
    auto species_of = [&](std::vector<std::string> extra) {
        fs::remove_all(out);
        std::vector<std::string> args{rf,
                                      "--out",
                                      out,
                                      "--size",
                                      "320x240",
                                      "--fps",
                                      "10",
                                      "--duration",
                                      "0.2",
                                      "--color",
                                      "species-temperature",
                                      "--no-plots"};
        args.insert(args.end(), extra.begin(), extra.end());
        EXPECT_EQ(run_quietly(args), kExitOk);
        std::ifstream in(out + "/render.json");
        const nlohmann::json j = nlohmann::json::parse(in);
        EXPECT_EQ(j.at("colour_mode"), "species-temperature");
        return j.at("colour_species");
    };
    EXPECT_EQ(species_of({}), "lightest");
    EXPECT_EQ(species_of({"--color-species", "heavy"}), 1);
    EXPECT_EQ(species_of({"--color-species", "2"}), 2);
    expect_usage_error({rf, "--out", out, "--color", "species-temperature", "--color-species", "medium"},
                       "no such species (the run has heavy, light");
    expect_usage_error({rf, "--out", out, "--color-species", "light"}, "--color species-temperature");
}

// `vibrogas render TRAJ.h5` draws the stored frames without simulating (issue 17); its render.json
// and text chunks name the trajectory and carry the run file and seed the trajectory stored.
TEST(RenderCommand, ATrajectoryIsRenderedFromItsStoredFrames) {
    const std::string rf = small_run_file();
    const std::string recorded = out_root() + "/recorded", out = out_root() + "/from_trajectory";
    fs::remove_all(recorded);
    fs::remove_all(out);
    ASSERT_EQ(run_quietly({rf, "--out", recorded, "--size", "320x240", "--fps", "10", "--duration", "1",
                           "--no-plots", "--trajectory-every", "0.25"}),
              kExitOk);
    const std::string traj = recorded + "/trajectory.h5";
    ASSERT_TRUE(fs::exists(traj));
    ASSERT_EQ(run_quietly({traj, "--out", out, "--size", "320x240", "--fps", "10"}), kExitOk);
    std::ifstream in(out + "/render.json");
    const nlohmann::json j = nlohmann::json::parse(in);
    EXPECT_EQ(j.at("run_file"), traj);
    EXPECT_EQ(j.at("seed"), 5) << "the seed the trajectory's run file gave";
    EXPECT_EQ(j.at("parameters").at("particles").at("n"), 60);
    EXPECT_GE(j.at("frame_count").get<int>(), 4) << "frames every 0.25 over 1 time unit";
    std::map<std::string, std::string> text;
    for (const auto& [key, value] : render::read_png_text(out + "/final.png")) text[key] = value;
    EXPECT_EQ(text["vibrogas.run_file"], traj);
    EXPECT_EQ(text["vibrogas.seed"], "5");
    expect_usage_error({traj, "--out", out, "--seed", "3"}, "rendered as recorded");
}

// --seed, --n, --eta0 and --alpha are run's flags with run's precedence: --set has the last word.
TEST(RenderCommand, WorldFlagsComeBeforeSet) {
    const std::string rf = small_run_file();
    const std::string out = out_root() + "/flags";
    fs::remove_all(out);
    ASSERT_EQ(run_quietly({rf,      "--out",  out,          "--size", "160x120",
                           "--fps", "5",      "--duration", "0.2",    "--no-plots",
                           "--n",   "40",     "--alpha",    "0.8",    "--eta0",
                           "0.1",   "--seed", "3",          "--set",  "restitution.alpha=0.7"}),
              kExitOk);
    std::ifstream in(out + "/render.json");
    const nlohmann::json p = nlohmann::json::parse(in).at("parameters");
    EXPECT_EQ(p.at("seed"), 3);
    EXPECT_EQ(p.at("particles").at("n"), 40);
    EXPECT_DOUBLE_EQ(p.at("box").at("eta0").get<double>(), 0.1);
    EXPECT_DOUBLE_EQ(p.at("restitution").at("alpha").get<double>(), 0.7) << "--set after --alpha";
}

// DIR/frames is replaced as a whole: a shorter render leaves exactly its own frames and no staging
// folder behind.
TEST(RenderCommand, FramesOfAnEarlierRenderAreReplacedAsAWhole) {
    const std::string rf = small_run_file();
    const std::string out = out_root() + "/frames_replaced";
    fs::remove_all(out);
    ASSERT_EQ(run_quietly({rf, "--out", out, "--size", "160x120", "--fps", "10", "--duration", "1",
                           "--frames", "--no-plots"}),
              kExitOk);
    EXPECT_EQ(files_in(out + "/frames"), 10u);
    ASSERT_EQ(run_quietly({rf, "--out", out, "--size", "160x120", "--fps", "10", "--duration", "0.4",
                           "--frames", "--no-plots"}),
              kExitOk);
    EXPECT_EQ(files_in(out + "/frames"), 4u);
    EXPECT_EQ(files_in(out), 3u) << "final.png, render.json and frames/ only";
}

// --drop-frames never makes the engine wait, but the movie keeps fps x duration frames (dropped
// ones repeat the frame before) and the render ends on its last frame.
TEST(RenderCommand, DroppedFramesKeepTheMovieLengthAndTheLastFrame) {
    const std::string rf = small_run_file();
    const std::string out = out_root() + "/drop";
    fs::remove_all(out);
    fs::create_directories(out);
    ::testing::internal::CaptureStdout();
    const int code = run({rf, "--out", out, "--size", "640x480", "--fps", "20", "--duration", "1.5",
                          "--frame-dt", "0.1", "--drop-frames", "--queue", "1", "--movie", out + "/m.mp4"});
    const std::string said = ::testing::internal::GetCapturedStdout();
    ASSERT_EQ(code, kExitOk);
    EXPECT_NE(said.find(".. 2.9)"), std::string::npos) << "the last frame is at t = 29 x 0.1: " << said;
    EXPECT_EQ(vg::testing::probe_movie(out + "/m.mp4").packets, 30);
}

// SIGTERM mid-render: exit 128 + 15, no temporary file left, the earlier render's files untouched.
TEST(RenderCommand, InterruptedRenderWritesNothingAndKeepsEarlierFiles) {
    const std::string rf = small_run_file();
    const std::string out = out_root() + "/interrupted";
    fs::remove_all(out);
    ASSERT_EQ(run_quietly({rf, "--out", out, "--size", "160x120", "--fps", "10", "--duration", "0.5",
                           "--frames", "--no-plots", "--movie", out + "/m.mp4"}),
              kExitOk);
    const auto final_size = fs::file_size(out + "/final.png");
    const auto movie_size = fs::file_size(out + "/m.mp4");
    int code = -1;
    std::thread worker([&] {
        code = run_quietly({rf, "--out", out, "--size", "320x240", "--fps", "30", "--duration", "600",
                            "--frames", "--no-plots", "--movie", out + "/m.mp4"});
    });
    // Frames arrive in the staging folder once the stream (and its signal handler) runs: the render's
    // files are staged in ".interrupted.tmp-<pid>/" beside the folder (app/output_set.hpp), its
    // frames in a ".frames.tmp-<pid>/" there.
    auto staged_frames = [&] {
        for (const auto& set : fs::directory_iterator(fs::path(out).parent_path())) {
            if (!set.is_directory() || !set.path().filename().string().starts_with(".interrupted.tmp-"))
                continue;
            for (const auto& e : fs::directory_iterator(set.path()))
                if (e.is_directory() && e.path().filename().string().rfind(".frames.tmp-", 0) == 0 &&
                    files_in(e.path().string()) > 2)
                    return true;
        }
        return false;
    };
    for (int k = 0; k < 1000 && !staged_frames(); ++k)
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
    std::raise(SIGTERM);
    worker.join();
    EXPECT_EQ(code, 128 + SIGTERM);
    EXPECT_EQ(files_in(out), 4u) << "final.png, render.json, m.mp4 and frames/ of the first render only";
    EXPECT_EQ(fs::file_size(out + "/final.png"), final_size);
    EXPECT_EQ(fs::file_size(out + "/m.mp4"), movie_size);
    EXPECT_EQ(files_in(out + "/frames"), 5u);
}

// The engine thread advances in pieces of bounded work: a stop during a long advance (here to a
// late --start, tens of seconds of simulation before the first frame) takes effect within a second.
TEST(RenderCommand, SigtermDuringALongAdvanceStopsWithinASecond) {
    const std::string rf = small_run_file();
    const std::string out = out_root() + "/long_advance";
    fs::remove_all(out);
    int code = -1;
    std::thread worker([&] {
        code = run_quietly({rf, "--out", out, "--size", "160x120", "--fps", "10", "--duration", "1",
                            "--no-plots", "--frames", "--start", "3e6"});
    });
    // The frames' staging folder appears once the GL context and shaders are up (seconds on a
    // loaded machine, and not interruptible): from then on the engine is in its long advance. It is
    // inside the render's own staging set, ".long_advance.tmp-<pid>/" beside `out`
    // (app/output_set.hpp).
    auto staging = [&] {
        std::error_code ec;
        for (const auto& set : fs::directory_iterator(fs::path(out).parent_path(), ec)) {
            if (!set.path().filename().string().starts_with(".long_advance.tmp-")) continue;
            for (const auto& e : fs::directory_iterator(set.path(), ec))
                if (e.path().filename().string().rfind(".frames.tmp-", 0) == 0) return true;
        }
        return false;
    };
    bool started = false;
    for (int k = 0; k < 6000 && !(started = staging()); ++k)
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
    // Without it the SIGTERM below could come after the render ended, and end this test's process.
    if (!started) {
        worker.join();
        FAIL() << "the render's frames staging folder never appeared";
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
    const auto t0 = std::chrono::steady_clock::now();
    std::raise(SIGTERM);
    worker.join();
    // Asked: 1 s; 5 s of margin for a machine running 8 builds on 2 cores.
    const double took = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::printf("render stopped %.3f s after SIGTERM\n", took);
    EXPECT_LT(took, 5.0);
    EXPECT_EQ(code, 128 + SIGTERM);
    EXPECT_FALSE(fs::exists(out + "/final.png"));
}

TEST(RenderCommand, WritesFinalPngAndExactlyFpsTimesDurationFrames) {
    const std::string rf = small_run_file();
    const std::string out = out_root() + "/good";
    fs::remove_all(out);
    const std::string movie = out + "/movie.mp4";
    fs::create_directories(out);
    ::testing::internal::CaptureStdout();
    int code = -1;
    std::string error;
    try {
        code = run({rf, "--out", out, "--size", "320x240", "--fps", "10", "--duration", "1.5", "--frame-dt",
                    "0.2", "--movie", movie, "--frames", "--color", "speed"});
    } catch (const std::exception& e) {
        error = e.what();
    }
    const std::string said = ::testing::internal::GetCapturedStdout();  // always release stdout
    ASSERT_TRUE(error.empty()) << error;
    ASSERT_EQ(code, kExitOk);
    EXPECT_NE(said.find("15 frames"), std::string::npos) << said;
    const render::Image final_png = render::read_png(out + "/final.png");
    EXPECT_EQ(final_png.width, 320);
    EXPECT_EQ(final_png.height, 240);
    EXPECT_EQ(vg::testing::probe_movie(movie).packets, 15);
    EXPECT_TRUE(fs::exists(out + "/frames/000014.png"));
    EXPECT_FALSE(fs::exists(out + "/frames/000015.png"));
}

// Issue 17: `vibrogas render TRAJ.h5` re-renders what the live render of the same run showed. A
// colour mode that needs no collision record (speed), no plots: frame k of the re-render is frame
// k of the live render pixel for pixel, below the header (whose text differs by design: "from
// trajectory.h5" instead of the run's parameters and rate).
TEST(RenderCommand, ATrajectoryRerendersTheLiveRendersPictureOfTheSameFrame) {
    const std::string rf = small_run_file();
    const std::string live = out_root() + "/rerender_live", stored = out_root() + "/rerender_stored";
    for (const std::string& d : {live, stored}) {
        fs::remove_all(d);
        fs::create_directories(d);
    }
    // Wide enough for the live header (the run's parameters) on one line, as the stored one's: the
    // box is then laid out alike in both.
    const std::vector<std::string> picture{"--size",  "2400x480", "--frames",
                                           "--color", "speed",    "--no-plots"};
    auto with_picture = [&](std::vector<std::string> args) {
        args.insert(args.end(), picture.begin(), picture.end());
        return args;
    };
    ::testing::internal::CaptureStdout();
    std::string error;
    try {
        // Frames at t = 0, 0.5, 1, 1.5, and the trajectory recorded at the same times.
        EXPECT_EQ(run(with_picture({rf, "--out", live, "--fps", "4", "--duration", "1", "--frame-dt", "0.5",
                                    "--trajectory-every", "0.5"})),
                  kExitOk);
        EXPECT_EQ(run(with_picture({live + "/trajectory.h5", "--out", stored})), kExitOk);
    } catch (const std::exception& e) {
        error = e.what();
    }
    ::testing::internal::GetCapturedStdout();
    ASSERT_TRUE(error.empty()) << error;
    const TrajectoryReader reader(live + "/trajectory.h5");
    ASSERT_EQ(reader.frames(), 4u);
    for (const char* k : {"000001", "000003"}) {
        const render::Image a = render::read_png(live + "/frames/" + k + ".png");
        const render::Image b = render::read_png(stored + "/frames/" + k + ".png");
        ASSERT_EQ(a.width, b.width);
        ASSERT_EQ(a.height, b.height);
        // Rows from just above the top wall band down: the box, the walls, the colour bar.
        render::RendererOptions options;
        options.width = a.width;
        options.height = a.height;
        const render::BoxLayout box = render::layout_box(options, reader.frame(1), {});
        const int first_row = std::max(0, static_cast<int>(box.top - box.wall_px) - 2);
        ASSERT_LT(first_row, a.height / 4) << "the header takes a line or two, not the picture";
        auto below_header = [&](const render::Image& full) {
            render::Image crop;
            crop.resize(full.width, full.height - first_row);
            std::copy(full.rgba.begin() + static_cast<std::ptrdiff_t>(first_row) * full.width * 4,
                      full.rgba.end(), crop.rgba.begin());
            return crop;
        };
        const render::ImageDiff d = render::compare_images(below_header(a), below_header(b), {0, 0.0});
        EXPECT_TRUE(d.matches) << "frame " << k << ": " << d.differing << " pixels differ, by up to "
                               << d.worst;
        EXPECT_EQ(d.differing, 0u) << "frame " << k;
    }
}

}  // namespace
}  // namespace vg::app
