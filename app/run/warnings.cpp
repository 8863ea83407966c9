#include "app/run/warnings.hpp"

#include <cmath>
#include <cstdio>

namespace vg::app {
namespace {

std::string num(double x) {
    char text[32];
    std::snprintf(text, sizeof text, "%.4g", x);
    return text;
}

}  // namespace

std::vector<std::string> run_warnings(const obs::SteadyStateDetector& detector, AveragingStart start,
                                      double t_avg0, double energy_at_start, double energy_at_end) {
    std::vector<std::string> out;
    if (detector.runaway()) {
        out.push_back(
            "the energy grows without bound (runaway: +" + num(100.0 * detector.last_drift()) +
            "% over the last windows before averaging): energy is put in faster than the collisions "
            "lose it, and the averages describe no steady state; add disks, lower alpha, or make a "
            "wall thermal");
    }
    if (start == AveragingStart::MaxTime) {
        out.push_back(
            "no steady state was found before the equilibration cap (t = " + num(t_avg0) +
            "; last window: " + (detector.reason().empty() ? "steady" : detector.reason()) +
            "): the averages may still drift; raise steady.max_time, or check the energy balance in "
            "run.json");
    }
    const double ratio = energy_at_end / energy_at_start;
    if (start != AveragingStart::Interrupted && std::isfinite(ratio) && energy_at_start > 0.0 &&
        (ratio > kAveragingEnergyFactor || ratio < 1.0 / kAveragingEnergyFactor)) {
        out.push_back("the kinetic energy changed by a factor " + num(ratio) +
                      " during the averaging: the averages are of a drifting state, not a steady one");
    }
    return out;
}

}  // namespace vg::app
