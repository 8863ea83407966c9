#pragma once
// A folder that one test owns alone: under the system temp folder, named by the process and the
// test (and a tag), emptied and created. Fixed names collided when two builds ran their suites on
// one machine at once, or tests of one binary shared a folder under ctest -j (MovieSink's
// count.mp4/.webm/.gif tests once shared "movie_count" and saw each other's temporaries).
//
// Rule: a test that lists, cleans or checks a folder for temporaries writes only under its own
// scratch_dir() or test_dir(); no test writes into a folder named by a constant.

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <string>

namespace vg::testing {

inline std::string current_test_name() {
    std::string name;
    if (const auto* info = ::testing::UnitTest::GetInstance()->current_test_info())
        name = std::string(info->test_suite_name()) + "." + info->name();
    std::replace(name.begin(), name.end(), '/', '_');  // parameterised test names
    return name;
}

// A fresh, empty folder on every call (a second call with the same tag empties it again).
inline std::filesystem::path scratch_dir(const std::string& tag = "") {
    std::string name = "vibrogas_" + std::to_string(::getpid());
    const std::string test = current_test_name();
    if (!test.empty()) name += "_" + test;
    if (!tag.empty()) name += "_" + tag;
    std::replace(name.begin(), name.end(), '/', '_');
    const std::filesystem::path dir = std::filesystem::temp_directory_path() / name;
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    return dir;
}

// The current test's own folder: emptied on the first call in a test, the same folder on every
// later call in that test (for helpers that build paths one file at a time).
inline std::filesystem::path test_dir() {
    static std::string owner;
    static std::filesystem::path dir;
    const std::string test = current_test_name();
    if (dir.empty() || owner != test) {
        owner = test;
        dir = scratch_dir("own");
    }
    return dir;
}

}  // namespace vg::testing
