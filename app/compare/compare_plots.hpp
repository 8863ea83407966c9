#pragma once
// PNG overlays of compared runs (needs the renderer): per profile and distribution column, the
// values of every run with error bars, and beneath them z against the reference run.

#include <string>
#include <vector>

#include "app/compare/run_comparison.hpp"
#include "app/compare/run_folder.hpp"

namespace vg::app::compare {

// Writes dir/<table>/<column>.png (e.g. dir/profiles/T.png, dir/cx_slices/P_all_y0.000-0.200.png)
// and returns how many. Throws UsageError when no offscreen renderer can be made.
std::size_t write_compare_plots(const std::vector<RunFolder>& runs, const RunComparison& c,
                                const std::string& dir);

}  // namespace vg::app::compare
