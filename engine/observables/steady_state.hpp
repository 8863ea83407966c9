#pragma once
// Steady-state detection from consecutive windows of a run (the criterion `vibrogas run` uses).
//
// Window k reports the time-averaged total kinetic energy E_k and the energy injected by the walls
// (I_k) and dissipated in collisions (D_k) during the window. Window k is "stationary" when
//   |E_k - E_{k-1}| <= tolerance * E_{k-1}      (no drift of the stored energy)   and
//   |I_k - D_k|     <= tolerance * I_k          (energy balance: what the walls give is lost)
// and the state is steady once the last `windows` windows are all stationary. With no injection
// (elastic or periodic walls, I_k = D_k = 0 for an elastic gas) the balance test is skipped.

#include <vector>

namespace vg::obs {

struct EnergyWindow {
    double t_end = 0.0;
    double mean_energy = 0.0;
    double injected = 0.0;
    double dissipated = 0.0;
};

class SteadyStateDetector {
public:
    SteadyStateDetector(int windows, double tolerance) : windows_(windows), tolerance_(tolerance) {}

    // Adds a window; returns true when the state is steady after it.
    bool add(const EnergyWindow& w);
    bool steady() const { return run_ >= windows_; }
    const std::vector<EnergyWindow>& history() const { return history_; }
    // Relative energy drift and balance residual of the last window (NaN before two windows).
    double last_drift() const { return drift_; }
    double last_balance() const { return balance_; }

private:
    int windows_;
    double tolerance_;
    int run_ = 0;  // consecutive stationary windows
    double drift_ = 0.0, balance_ = 0.0;
    std::vector<EnergyWindow> history_;
};

}  // namespace vg::obs
