#pragma once
// An Explorer in script (lockstep) mode on a small vibrated gas, drawing 960x540 frames, or the
// test skipped with the reason when no offscreen renderer starts (failed under
// VIBROGAS_REQUIRE_RENDER=1, as the renderer tests do).

#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>

#include "app/cli_errors.hpp"
#include "app/explore/explorer.hpp"
#include "render/gl/gl_context.hpp"
#include "tests/support/scratch_dir.hpp"

namespace vg::testing {

// 200 disks at eta0 = 0.05 between vibrating walls (the paper's section III gas, smaller).
inline const char* const kSmallGas = R"(seed = 3
[particles]
n = 200
[box]
eta0 = 0.05
[restitution]
alpha = 0.9
)";

// Two species, 150 "small" and 30 "big" disks.
inline const char* const kMixture = R"(seed = 5
[box]
eta0 = 0.06
[[species]]
name = "small"
count = 150
[[species]]
name = "big"
diameter = 2.0
mass = 4.0
count = 30
[restitution]
alpha = 0.9
)";

class ExploreTest : public ::testing::Test {
  protected:
    void SetUp() override {
        dir_ = vg::testing::scratch_dir();
        try {
            auto context = render::create_context(render::GlBackend::OsMesa);
        } catch (const std::exception& e) {
            const char* v = std::getenv("VIBROGAS_REQUIRE_RENDER");
            if (v != nullptr && std::string(v) == "1") FAIL() << e.what() << " (VIBROGAS_REQUIRE_RENDER=1)";
            GTEST_SKIP() << "no offscreen renderer: " << e.what();
        }
    }

    std::string write(const std::string& name, const std::string& text) {
        const std::string path = (dir_ / name).string();
        std::ofstream(path) << text;
        return path;
    }

    std::unique_ptr<app::explore::Explorer> open(const std::string& toml = kSmallGas) {
        app::explore::ExplorerOptions o;
        o.run_path = write("gas.toml", toml);
        o.mode = app::explore::EngineMode::Lockstep;
        o.out_dir = dir_.string();
        o.width = 960;
        o.height = 540;
        return std::make_unique<app::explore::Explorer>(o);
    }

    // Runs script lines as a script does (parse_action, then Explorer::apply).
    static void play(app::explore::Explorer& e, const std::string& lines) {
        std::istringstream in(lines);
        for (std::string line; std::getline(in, line);)
            if (auto a = app::explore::parse_action(line)) e.apply(*a);
    }

    std::filesystem::path dir_;
};

}  // namespace vg::testing
