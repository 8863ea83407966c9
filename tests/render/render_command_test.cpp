// `vibrogas render`: bad input is one UsageError (exit code 2 in main) before any output is made;
// a short good run writes final.png and a movie with exactly fps x duration frames.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "app/cli_errors.hpp"
#include "app/commands.hpp"
#include "movie_probe.hpp"
#include "render/png_io.hpp"

namespace vg::app {
namespace {

namespace fs = std::filesystem;

const std::string kOut = std::string(VIBROGAS_TEST_OUTPUT_DIR) + "/cli";

std::string small_run_file() {
    fs::create_directories(kOut);
    const std::string path = kOut + "/small.toml";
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
    const std::string out = kOut + "/bad";
    expect_usage_error({rf, "--out", out, "--color", "rainbow"}, "unknown colour mode 'rainbow'");
    expect_usage_error({rf, "--out", out, "--size", "12x12"}, "impossible");
    expect_usage_error({rf, "--out", out, "--size", "big"}, "WIDTHxHEIGHT");
    expect_usage_error({rf, "--out", out, "--size", "641x480", "--movie", out + "/m.mp4"}, "even");
    expect_usage_error({rf, "--out", out, "--movie", out + "/m.avi"}, ".mp4, .webm or .gif");
    expect_usage_error({rf, "--out", out, "--fps", "0"}, "--fps");
    expect_usage_error({rf, "--out", out, "--duration", "-1"}, "--duration");
    expect_usage_error({rf, "--out", "/proc/vibrogas-cannot-write"}, "output folder");
    expect_usage_error({kOut + "/missing.toml", "--out", out}, "missing.toml");
    EXPECT_FALSE(fs::exists(out + "/final.png"));
}

TEST(RenderCommand, WritesFinalPngAndExactlyFpsTimesDurationFrames) {
    const std::string rf = small_run_file();
    const std::string out = kOut + "/good";
    fs::remove_all(out);
    const std::string movie = out + "/movie.mp4";
    fs::create_directories(out);
    testing::internal::CaptureStdout();
    int code = -1;
    std::string error;
    try {
        code = run({rf, "--out", out, "--size", "320x240", "--fps", "10", "--duration", "1.5", "--frame-dt", "0.2",
                    "--movie", movie, "--frames", "--color", "speed"});
    } catch (const std::exception& e) {
        error = e.what();
    }
    const std::string said = testing::internal::GetCapturedStdout();  // always release stdout
    ASSERT_TRUE(error.empty()) << error;
    ASSERT_EQ(code, kExitOk);
    EXPECT_NE(said.find("15 frames"), std::string::npos) << said;
    const render::Image final_png = render::read_png(out + "/final.png");
    EXPECT_EQ(final_png.width, 320);
    EXPECT_EQ(final_png.height, 240);
    EXPECT_EQ(render::testing::probe_movie(movie).packets, 15);
    EXPECT_TRUE(fs::exists(out + "/frames/000014.png"));
    EXPECT_FALSE(fs::exists(out + "/frames/000015.png"));
}

}  // namespace
}  // namespace vg::app
