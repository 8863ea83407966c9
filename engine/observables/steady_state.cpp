#include "engine/observables/steady_state.hpp"

#include <cmath>
#include <limits>

namespace vg::obs {

bool SteadyStateDetector::add(const EnergyWindow& w) {
    history_.push_back(w);
    if (history_.size() < 2) {
        drift_ = balance_ = std::numeric_limits<double>::quiet_NaN();
        return false;
    }
    const EnergyWindow& prev = history_[history_.size() - 2];
    drift_ = std::abs(w.mean_energy - prev.mean_energy) / prev.mean_energy;
    const bool injecting = std::abs(w.injected) > 0.0;
    balance_ = injecting ? std::abs(w.injected - w.dissipated) / std::abs(w.injected) : 0.0;
    const bool ok = drift_ <= tolerance_ && balance_ <= tolerance_;
    run_ = ok ? run_ + 1 : 0;
    return steady();
}

}  // namespace vg::obs
