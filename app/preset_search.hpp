#pragma once
// Presets by name: `vibrogas run default` (and render, sweep) reads default.toml from the first of
// these folders that has it:
//   1. $VIBROGAS_PRESETS, when set (a folder of .toml run files);
//   2. <folder of the running binary>/../share/vibrogas/presets (where `cmake --install` puts them);
//   3. the source tree's assets/presets (compiled in: a build run from its tree before installing).
// A name is looked up only when it is not a file: an existing path always wins, and a name with a
// '/' or ending in ".toml" is always a path.

#include <filesystem>
#include <string>
#include <vector>

namespace vg::app {

// The preset folders in search order (those that exist).
std::vector<std::filesystem::path> preset_folders();

// `name_or_path` as is when it is a file or looks like a path; else the preset of that name.
// Throws UsageError naming the presets there are when there is no such file and no such preset.
std::string find_run_file(const std::string& name_or_path);

struct PresetInfo {
    std::string name;  // file stem
    std::filesystem::path path;
    std::string description;  // the first line of the file's header comment
};

// Every preset, by name; a name in an earlier folder hides the same name in a later one.
std::vector<PresetInfo> list_presets();

}  // namespace vg::app
