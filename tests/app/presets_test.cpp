// Every preset shipped in assets/presets is a valid run file that builds a World: the presets are
// the user's starting points (one per figure or table of the paper), so none may rot.
#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <string>

#include <toml++/toml.h>
#include <nlohmann/json.hpp>

#include "app/run_file/run_file.hpp"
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

namespace {

// Every leaf of a JSON object under its dotted path ("box.eta0", "species[0].mass").
void leaves(const nlohmann::json& j, const std::string& path, std::map<std::string, nlohmann::json>& out) {
    if (j.is_object()) {
        for (const auto& [k, v] : j.items()) leaves(v, path.empty() ? k : path + "." + k, out);
    } else if (j.is_array() && !j.empty() && j.front().is_object()) {
        for (std::size_t i = 0; i < j.size(); ++i) leaves(j[i], path + "[" + std::to_string(i) + "]", out);
    } else {
        out[path] = j;
    }
}

std::map<std::string, nlohmann::json> parameters(const vg::app::RunFile& run) {
    std::map<std::string, nlohmann::json> out;
    leaves(vg::app::to_json(run), "", out);
    out.erase("title");  // a preset says what it reproduces; a run file need not
    return out;
}

const char* const kDefaultPreset = "assets/presets/default.toml";

}  // namespace

// README: default.toml "lists every key with its default". A run file that leaves a key out must get
// the value default.toml shows (the paper's default gas: alpha = 0.9, pdf_bins = 120, average.time =
// 40000, output.dir = out/<run file name>), compared key by key over every parameter of the manifest.
TEST(Presets, BuiltInDefaultsAreTheValuesOfDefaultToml) {
    const auto preset = parameters(vg::app::load_run_file(kDefaultPreset, {}));
    // An empty run file of the same name (output.dir derives from the file name).
    const auto builtin = parameters(vg::app::parse_run_file("", kDefaultPreset, {}));
    for (const auto& [key, value] : builtin) {
        ASSERT_TRUE(preset.contains(key)) << key;
        EXPECT_EQ(preset.at(key), value)
            << "built-in default of '" << key << "' differs from " << kDefaultPreset;
    }
    EXPECT_EQ(preset.size(), builtin.size());
}

// ... and default.toml shows every key (a key missing there would hide its default from the user).
TEST(Presets, DefaultTomlShowsEveryKey) {
    const toml::table file = toml::parse_file(kDefaultPreset);
    for (const auto& [key, value] : parameters(vg::app::parse_run_file("", kDefaultPreset, {}))) {
        std::string path = key;
        // One [walls] table sets both sides; [initial.given] lists particles and has no default.
        for (const char* side : {"walls.bottom.", "walls.top."})
            if (path.starts_with(side)) path = "walls." + path.substr(std::string(side).size());
        if (path == "initial.given_particles") continue;
        EXPECT_TRUE(file.at_path(path).node() != nullptr)
            << kDefaultPreset << " does not show '" << path << "'";
    }
}
