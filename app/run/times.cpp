#include "app/run/times.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace vg::app {

double mean_free_time(const WorldDef& r) {
    double n = 0.0, sig = 0.0;
    for (const auto& s : r.species) {
        n += static_cast<double>(s.count);
        sig += static_cast<double>(s.count) * s.diameter;
    }
    const double rho = n / (r.lx * r.ly);
    const double lambda = 1.0 / (2.0 * std::numbers::sqrt2 * rho * (sig / n));
    return lambda / driving_speed(r);
}

double driving_speed(const WorldDef& r) {
    double v = std::sqrt(r.initial.temperature);
    for (const WallDef* w : {&r.bottom, &r.top}) {
        if (w->kind == WallKind::Sawtooth) v = std::max(v, w->velocity);
        if (w->kind == WallKind::Thermal) v = std::max(v, std::sqrt(w->temperature));
        if (w->kind == WallKind::Sinusoidal)
            v = std::max(v, 2.0 * std::numbers::pi * w->frequency * w->amplitude);
    }
    return v;
}

RunTimes run_times(const RunFile& run, const WorldDef& resolved) {
    RunTimes t{};
    t.tau = mean_free_time(resolved);
    t.sample_interval = run.average.sample_interval > 0.0 ? run.average.sample_interval : 0.25 * t.tau;
    t.window = run.steady.window_time > 0.0 ? run.steady.window_time : 50.0 * t.tau;
    t.max_time = run.steady.max_time > 0.0 ? run.steady.max_time : 50.0 * t.window;
    return t;
}

obs::EnergyWindow energy_flows(double t_end, double mean_energy, const Counters& from, const Counters& to) {
    return {t_end, mean_energy,
            (to.energy_injected + to.energy_driven) - (from.energy_injected + from.energy_driven),
            to.energy_dissipated - from.energy_dissipated, to.energy_exchanged - from.energy_exchanged};
}

}  // namespace vg::app
