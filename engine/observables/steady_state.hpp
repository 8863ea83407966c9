#pragma once
// Steady-state detection from consecutive windows of a run (the criterion `vibrogas run` uses).
//
// Window k reports the time-averaged total kinetic energy E_k, the net energy given by the sources
// (walls and driving, I_k), the energy dissipated in collisions (D_k) and the gross exchange with
// the sources (X_k, the sum of |energy change| over wall hits and kicks). Window k is "stationary"
// when
//   |E_k - E_{k-1}| <= tolerance * E_{k-1}              (no drift of the stored energy)   and
//   |I_k - D_k|     <= tolerance * max(X_k, |I_k|)      (energy balance: what is given is lost)
// and the state is steady once the last `windows` windows are all stationary. A sawtooth wall only
// gives (X = I: the balance relative to the injection). A thermal wall gives and takes, so with an
// elastic gas I averages to zero while X does not, and the balance is relative to the exchange.
// With nothing exchanged (elastic or periodic walls, no driving) the balance test is skipped.

#include <vector>

namespace vg::obs {

struct EnergyWindow {
    double t_end = 0.0;
    double mean_energy = 0.0;
    double injected = 0.0;  // net, walls and driving
    double dissipated = 0.0;
    double exchanged = 0.0;  // gross, walls and driving (0 = not measured: |injected| is used)
};

// (I - D) / max(X, |I|): the signed balance residual of the rule above; NaN when nothing was
// exchanged (no scale: elastic gas between elastic walls, or a freely cooling one).
double energy_balance(double injected, double dissipated, double exchanged);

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
