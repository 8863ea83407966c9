#pragma once
// Steady-state detection from consecutive windows of a run (the criterion `vibrogas run` uses).
//
// Window k reports the time-averaged total kinetic energy E_k, the net energy given by the sources
// (walls and driving, I_k), the energy dissipated in collisions (D_k), the gross exchange with the
// sources (X_k, the sum of |energy change| over wall hits and kicks), the pair collisions per
// disk it held (C_k) and the standard error s_k of E_k from the window's own fluctuations (its
// samples cut into sub-blocks). The state is steady after window k when, over the last `windows`
// windows,
//   1. every window held at least `min_collisions_per_disk` collisions per disk: fewer, and its
//      mean energy is the starting state's, not the gas's (walls.velocity = 1e4 was once declared
//      steady after one collision);
//   2. each window mean differs from the one before by at most max(tolerance E, 3 sqrt(s_k^2 +
//      s_{k-1}^2)), and so does the last from the one before the first (no slow drift made of
//      small steps): differences within the windows' own fluctuations are no trend. A fixed
//      tolerance alone refused the thermal-wall gas, whose window energies fluctuate by 10%;
//   3. the energy balance holds over those windows together: |sum I - sum D| <= tolerance *
//      max(sum X, |sum I|). Energy lost with nothing given (a freely cooling gas) never balances.
//      With nothing exchanged and nothing lost (an elastic gas between elastic walls) the balance
//      test is skipped.
// A runaway is energy rising beyond those bounds in every one of the last `windows` steps: put in
// faster than it is lost (two disks between sawtooth walls grew to T = 1e11).

#include <string>
#include <vector>

#include "engine/state_bytes.hpp"

namespace vg::obs {

struct EnergyWindow {
    double t_end = 0.0;
    double mean_energy = 0.0;
    double injected = 0.0;  // net, walls and driving
    double dissipated = 0.0;
    double exchanged = 0.0;             // gross, walls and driving (0 = not measured: |injected| is used)
    double collisions_per_disk = -1.0;  // pair collisions x 2 / N in the window (< 0: not measured)
    double energy_error = 0.0;          // standard error of mean_energy (0: not measured)
};

// Standard error of the mean of `samples` (in time order) from `blocks` consecutive sub-block
// means, so that correlated neighbours do not shrink it; 0 with fewer samples than blocks.
double block_error(const std::vector<double>& samples, int blocks = 8);

// (I - D) / max(X, |I|): the signed balance residual of the rule above; NaN when nothing was
// exchanged and nothing lost (no scale: elastic gas between elastic walls), -inf when energy was
// lost with nothing given (a freely cooling gas).
double energy_balance(double injected, double dissipated, double exchanged);

class SteadyStateDetector {
  public:
    static constexpr double kSigmas = 3.0;  // window differences beyond 3 standard errors are a trend

    SteadyStateDetector(int windows, double tolerance, double min_collisions_per_disk = 0.0)
        : windows_(windows), tolerance_(tolerance), min_collisions_(min_collisions_per_disk) {}

    // Adds a window; returns true when the state is steady after it.
    bool add(const EnergyWindow& w);
    bool steady() const { return steady_; }
    bool runaway() const { return runaway_; }
    // Why the last window did not make the state steady ("" when it did): for the manifest and
    // the warning of a run that hit its cap.
    const std::string& reason() const { return reason_; }
    const std::vector<EnergyWindow>& history() const { return history_; }
    // Relative change of the mean energy across the tested windows, and the balance residual over
    // them (NaN before enough windows).
    double last_drift() const { return drift_; }
    double last_balance() const { return balance_; }
    // The windows and the verdict so far as bytes (checkpoints); load() into a detector with the
    // same windows and tolerance.
    void save(ByteWriter& out) const;
    void load(ByteReader& in);

  private:
    int windows_;
    double tolerance_;
    double min_collisions_;
    bool steady_ = false, runaway_ = false;
    std::string reason_ = "no window yet";
    double drift_ = 0.0, balance_ = 0.0;
    std::vector<EnergyWindow> history_;
};

}  // namespace vg::obs
