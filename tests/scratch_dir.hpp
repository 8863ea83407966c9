#pragma once
// A fresh scratch folder for one test: under the system temp folder, named by the process and the
// test (and a tag), emptied and created. Fixed names collided when two builds ran their suites on
// one machine at once, or tests of one binary shared a folder under ctest -j.

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <string>

namespace vg::testing {

inline std::filesystem::path scratch_dir(const std::string& tag = "") {
    std::string name = "vibrogas_" + std::to_string(::getpid());
    if (const auto* info = ::testing::UnitTest::GetInstance()->current_test_info())
        name += std::string("_") + info->test_suite_name() + "." + info->name();
    if (!tag.empty()) name += "_" + tag;
    std::replace(name.begin(), name.end(), '/', '_');  // parameterised test names
    const std::filesystem::path dir = std::filesystem::temp_directory_path() / name;
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    return dir;
}

}  // namespace vg::testing
