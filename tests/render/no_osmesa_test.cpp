// A machine without OSMesa: the renderer reports it as RenderUnavailable (and `vibrogas render`
// as one line with exit code 2), never a crash. Its own executable: the library is opened once per
// process, so the missing library must be chosen before anything else touches the renderer.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "app/cli_errors.hpp"
#include "app/commands.hpp"
#include "render/gl/gl_context.hpp"
#include "tests/support/scratch_dir.hpp"

namespace vg::render {
namespace {

TEST(NoOsMesa, ContextCreationAndTheCommandFailWithOneClearLine) {
    ::setenv("VIBROGAS_OSMESA_LIBRARY", "libvibrogas-no-such-osmesa.so", 1);
    try {
        auto context = create_osmesa_context();
        FAIL() << "expected RenderUnavailable";
    } catch (const RenderUnavailable& e) {
        EXPECT_NE(std::string(e.what()).find("no OSMesa"), std::string::npos) << e.what();
        // It names the library it was told to open and what to do about it.
        EXPECT_NE(std::string(e.what()).find("VIBROGAS_OSMESA_LIBRARY=libvibrogas-no-such-osmesa.so"),
                  std::string::npos)
            << e.what();
        EXPECT_NE(std::string(e.what()).find("unset it"), std::string::npos) << e.what();
    }

    const std::string dir = vg::testing::scratch_dir().string();
    std::ofstream(dir + "/r.toml") << "[particles]\nn = 20\n";
    CLI::App cli{"test"};
    int code = 0;
    app::add_render_command(cli, code);
    const std::string rf = dir + "/r.toml", movie = dir + "/m.mp4";
    const char* argv[] = {"vibrogas", "render", rf.c_str(), "--out", dir.c_str(), "--movie", movie.c_str()};
    try {
        cli.parse(7, argv);
        FAIL() << "expected a usage error";
    } catch (const app::UsageError& e) {
        EXPECT_NE(std::string(e.what()).find("no offscreen renderer"), std::string::npos) << e.what();
    }
    EXPECT_FALSE(std::filesystem::exists(movie));
    EXPECT_FALSE(std::filesystem::exists(dir + "/final.png"));
}

}  // namespace
}  // namespace vg::render
