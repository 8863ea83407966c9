// Every preset shipped in assets/presets is a valid run file that builds a World: the presets are
// the user's starting points (one per figure or table of the paper), so none may rot.
#include <gtest/gtest.h>

#include <filesystem>

#include "app/run_file.hpp"
#include "engine/world.hpp"

namespace fs = std::filesystem;

TEST(Presets, EveryShippedPresetLoadsValidatesAndBuildsAWorld) {
    // Tests run from the source tree (see tests/CMakeLists.txt).
    const fs::path dir = "assets/presets";
    ASSERT_TRUE(fs::is_directory(dir)) << "run from the project root";
    int checked = 0;
    for (const auto& entry : fs::directory_iterator(dir)) {
        if (entry.path().extension() != ".toml") continue;
        SCOPED_TRACE(entry.path().string());
        vg::app::RunFile run;
        ASSERT_NO_THROW(run = vg::app::load_run_file(entry.path().string(), {}));
        EXPECT_FALSE(vg::check(run.world).has_value());
        EXPECT_FALSE(run.title.empty()) << "a preset says what it reproduces";
        vg::World world(run.world);
        EXPECT_GT(world.size(), 0u);
        ++checked;
    }
    EXPECT_GE(checked, 5);
}
