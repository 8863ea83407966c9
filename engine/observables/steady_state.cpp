#include "engine/observables/steady_state.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace vg::obs {

double energy_balance(double injected, double dissipated, double exchanged) {
    const double scale = std::max(exchanged, std::abs(injected));
    return scale > 0.0 ? (injected - dissipated) / scale : std::numeric_limits<double>::quiet_NaN();
}

bool SteadyStateDetector::add(const EnergyWindow& w) {
    history_.push_back(w);
    if (history_.size() < 2) {
        drift_ = balance_ = std::numeric_limits<double>::quiet_NaN();
        return false;
    }
    const EnergyWindow& prev = history_[history_.size() - 2];
    drift_ = std::abs(w.mean_energy - prev.mean_energy) / prev.mean_energy;
    const double b = energy_balance(w.injected, w.dissipated, w.exchanged);
    balance_ = std::isnan(b) ? 0.0 : std::abs(b);
    const bool ok = drift_ <= tolerance_ && balance_ <= tolerance_;
    run_ = ok ? run_ + 1 : 0;
    return steady();
}

}  // namespace vg::obs
