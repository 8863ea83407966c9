#pragma once
// save-runfile: the explorer's current parameters as a run file `vibrogas run` accepts. It is the
// run file the explorer was opened with, with every change made since applied to its TOML table
// (the same "key=value" overrides as --set), written out by toml++, and the log of parameter
// changes with their simulated times as comments at the top, so anyone can trace where it came from.

#include <string>
#include <vector>

#include "app/explore/simulation.hpp"

namespace vg::app::explore {

// The text of the run file. Throws UsageError when the original cannot be read.
std::string runfile_text(const std::string& original_path, const std::vector<std::string>& overrides,
                         const std::vector<ParameterChange>& log, double time_now);

}  // namespace vg::app::explore
