// Presets by name (app/preset_search.hpp).
#include "app/preset_search.hpp"

#include <unistd.h>

#include <algorithm>
#include <array>
#include <cstdlib>
#include <fstream>
#include <map>

#include "app/cli_errors.hpp"

#ifndef VIBROGAS_SOURCE_DIR
#error "VIBROGAS_SOURCE_DIR must name the source tree (app/CMakeLists.txt defines it)"
#endif

namespace vg::app {
namespace fs = std::filesystem;

namespace {

fs::path running_binary() {
    std::array<char, 4096> buf{};
    const ssize_t n = ::readlink("/proc/self/exe", buf.data(), buf.size() - 1);
    return n > 0 ? fs::path(std::string(buf.data(), static_cast<std::size_t>(n))) : fs::path();
}

std::string first_comment_line(const fs::path& file) {
    std::ifstream in(file);
    std::string line;
    while (std::getline(in, line)) {
        const auto b = line.find_first_not_of(" \t");
        if (b == std::string::npos) continue;
        if (line[b] != '#') return "";  // no header comment
        std::string text = line.substr(b + 1);
        text.erase(0, text.find_first_not_of(" \t"));
        while (!text.empty() && (text.back() == ' ' || text.back() == '\r')) text.pop_back();
        return text;
    }
    return "";
}

}  // namespace

std::vector<fs::path> preset_folders() {
    std::vector<fs::path> candidates;
    if (const char* env = std::getenv("VIBROGAS_PRESETS"); env != nullptr && *env != '\0')
        candidates.emplace_back(env);
    if (const fs::path exe = running_binary(); !exe.empty())
        candidates.push_back(exe.parent_path().parent_path() / "share" / "vibrogas" / "presets");
    candidates.push_back(fs::path(VIBROGAS_SOURCE_DIR) / "assets" / "presets");
    std::vector<fs::path> out;
    for (const auto& c : candidates) {
        std::error_code ec;
        if (fs::is_directory(c, ec)) out.push_back(c.lexically_normal());
    }
    return out;
}

std::string find_run_file(const std::string& name_or_path) {
    std::error_code ec;
    if (fs::exists(name_or_path, ec) || name_or_path.find('/') != std::string::npos ||
        name_or_path.ends_with(".toml") || name_or_path.empty()) {
        return name_or_path;
    }
    for (const auto& dir : preset_folders()) {
        const fs::path p = dir / (name_or_path + ".toml");
        if (fs::is_regular_file(p, ec)) return p.string();
    }
    std::string names;
    for (const auto& p : list_presets()) names += (names.empty() ? "" : ", ") + p.name;
    throw UsageError(name_or_path + ": no such run file, and no preset of that name (" +
                     (names.empty() ? std::string("no preset folder found; see `vibrogas presets`")
                                    : "presets: " + names) +
                     ")");
}

std::vector<PresetInfo> list_presets() {
    std::map<std::string, PresetInfo> by_name;
    for (const auto& dir : preset_folders()) {
        std::error_code ec;
        for (const auto& entry : fs::directory_iterator(dir, ec)) {
            if (!entry.is_regular_file() || entry.path().extension() != ".toml") continue;
            const std::string name = entry.path().stem().string();
            if (by_name.contains(name)) continue;  // an earlier folder has it
            by_name[name] = {name, entry.path(), first_comment_line(entry.path())};
        }
    }
    std::vector<PresetInfo> out;
    for (auto& [name, info] : by_name) out.push_back(std::move(info));
    return out;
}

}  // namespace vg::app
