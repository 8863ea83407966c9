#pragma once
// The warnings of a finished run: every reason its numbers may not describe a steady state. Each
// is printed under the summary and written into summary.json's "warnings", so a result that looks
// like every other one cannot hide it.

#include <string>
#include <vector>

#include "app/run/manifest.hpp"
#include "engine/observables/steady_state.hpp"

namespace vg::app {

// Energy changing by more than this factor between the start and the end of the averaging is no
// steady state, whatever the detector said when averaging began.
inline constexpr double kAveragingEnergyFactor = 3.0;

std::vector<std::string> run_warnings(const obs::SteadyStateDetector& detector, AveragingStart start,
                                      double t_avg0, double energy_at_start, double energy_at_end);

}  // namespace vg::app
