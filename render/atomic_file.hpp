#pragma once
// Atomic output: write to a temporary name in the same folder, rename onto the final name when
// complete. A killed or failed writer leaves the old file (or none), never a half-written one.

#include <string>

namespace vg::render {

// A new empty file "<dir>/.<name>.tmp-<pid>-<k>" beside `path`, no other writer's (O_EXCL); throws
// std::runtime_error saying so when the folder is missing or not writable.
std::string temporary_name_for(const std::string& path);

// Renames `temporary` onto `path`; throws std::runtime_error naming both on failure.
void commit_file(const std::string& temporary, const std::string& path);

}  // namespace vg::render
