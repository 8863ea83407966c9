#pragma once
// `vibrogas bench --case explore`: the explorer's speed targets of issue 15, measured on the UI
// thread with the engine in its own thread running flat out (as a person at the window has it):
//   - a 1280x720 UI frame (scene, plots, panel, readback) in under 50 ms, N = 500;
//   - at N = 2000, at least 20 frames of motion (new engine frames shown) per second;
//   - at N = 10^5, the UI answers within 100 ms: from a key press (space: pause) to the drawn
//     frame that shows its effect.
// Wall times on a shared machine say as much about the neighbours as about the explorer, so the
// UI thread's CPU time is printed beside them.

#include <iosfwd>
#include <string>

#include <nlohmann/json.hpp>

namespace vg::app::explore {

struct ExploreBenchOptions {
    std::string run_path;  // the gas (default preset); N is set per measurement
    double seconds = 3.0;  // per measurement
    std::string backend = "osmesa";
    bool large = true;  // include the N = 10^5 measurement
};

nlohmann::json bench_explore(const ExploreBenchOptions& options, std::ostream& progress);

}  // namespace vg::app::explore
