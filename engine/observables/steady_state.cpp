#include "engine/observables/steady_state.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace vg::obs {

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::string percent(double x) {
    char text[32];
    std::snprintf(text, sizeof text, "%.3g%%", 100.0 * x);
    return text;
}
}  // namespace

double energy_balance(double injected, double dissipated, double exchanged) {
    const double scale = std::max(exchanged, std::abs(injected));
    if (scale > 0.0) return (injected - dissipated) / scale;
    return dissipated > 0.0 ? -std::numeric_limits<double>::infinity() : kNaN;
}

double block_error(const std::vector<double>& x, int blocks) {
    const std::size_t n = x.size(), b = static_cast<std::size_t>(std::max(blocks, 2));
    if (n < b) return 0.0;
    std::vector<double> means(b, 0.0);
    for (std::size_t k = 0; k < b; ++k) {
        const std::size_t from = k * n / b, to = (k + 1) * n / b;
        for (std::size_t i = from; i < to; ++i) means[k] += x[i];
        means[k] /= static_cast<double>(to - from);
    }
    double m = 0.0;
    for (double v : means) m += v / static_cast<double>(b);
    double ss = 0.0;
    for (double v : means) ss += (v - m) * (v - m);
    return std::sqrt(ss / static_cast<double>(b * (b - 1)));
}

void SteadyStateDetector::save(ByteWriter& out) const {
    out.tag("STDY");
    out.put<std::uint8_t>(steady_);
    out.put<std::uint8_t>(runaway_);
    out.put_string(reason_);
    out.put(drift_);
    out.put(balance_);
    out.put<std::uint64_t>(history_.size());
    for (const EnergyWindow& w : history_)
        for (double v : {w.t_end, w.mean_energy, w.injected, w.dissipated, w.exchanged, w.collisions_per_disk,
                         w.energy_error})
            out.put(v);
}

void SteadyStateDetector::load(ByteReader& in) {
    in.expect_tag("STDY");
    steady_ = in.get_bool("steady-state verdict");
    runaway_ = in.get_bool("steady-state runaway");
    reason_ = in.get_string("steady-state reason");
    drift_ = in.get<double>("steady-state drift");
    balance_ = in.get<double>("steady-state balance");
    history_.resize(in.count(56, "steady-state windows"));
    for (EnergyWindow& w : history_)
        for (double* v : {&w.t_end, &w.mean_energy, &w.injected, &w.dissipated, &w.exchanged,
                          &w.collisions_per_disk, &w.energy_error})
            *v = in.get<double>("steady-state window");
}

bool SteadyStateDetector::add(const EnergyWindow& w) {
    history_.push_back(w);
    steady_ = runaway_ = false;
    const std::size_t m = static_cast<std::size_t>(std::max(windows_, 1));
    if (history_.size() < m + 1) {
        drift_ = balance_ = kNaN;
        reason_ = "fewer than " + std::to_string(m + 1) + " windows so far";
        return false;
    }
    // Windows first-1 .. last: m steps between m + 1 windows; the flows of the last m.
    const std::size_t last = history_.size() - 1, first = last - m + 1;
    auto bound = [&](const EnergyWindow& a, const EnergyWindow& b) {
        return std::max(
            tolerance_ * std::abs(a.mean_energy),
            kSigmas * std::sqrt(a.energy_error * a.energy_error + b.energy_error * b.energy_error));
    };
    bool steps_ok = true, all_up = true;
    double inj = 0.0, dis = 0.0, exch = 0.0, fewest = std::numeric_limits<double>::infinity();
    for (std::size_t k = first; k <= last; ++k) {
        const EnergyWindow &a = history_[k - 1], &b = history_[k];
        const double step = b.mean_energy - a.mean_energy;
        steps_ok = steps_ok && std::abs(step) <= bound(a, b);
        all_up = all_up && step > bound(a, b);
        inj += b.injected;
        dis += b.dissipated;
        exch += b.exchanged;
        if (b.collisions_per_disk >= 0.0) fewest = std::min(fewest, b.collisions_per_disk);
    }
    const EnergyWindow &e0 = history_[first - 1], &e1 = history_[last];
    const double change = e1.mean_energy - e0.mean_energy;
    drift_ = e0.mean_energy > 0.0 ? change / e0.mean_energy : kNaN;
    const bool span_ok = std::abs(change) <= bound(e0, e1);
    runaway_ = all_up;
    const double b = energy_balance(inj, dis, exch);
    balance_ = std::isnan(b) ? 0.0 : std::abs(b);

    if (fewest < min_collisions_) {
        reason_ = "a window held only " + std::to_string(fewest) + " collisions per disk (at least " +
                  std::to_string(min_collisions_) + " needed)";
    } else if (!(steps_ok && span_ok)) {
        reason_ = "the window energies " + std::string(change > 0 ? "rise" : "fall") + " by " +
                  percent(drift_) + " over the last " + std::to_string(m + 1) +
                  " windows, beyond their fluctuations";
    } else if (!(balance_ <= tolerance_)) {
        reason_ = std::isinf(b) ? "energy is lost and none is put in (a cooling gas)"
                                : "the energy balance is off by " + percent(balance_);
    } else {
        reason_.clear();
        steady_ = true;
    }
    return steady_;
}

}  // namespace vg::obs
