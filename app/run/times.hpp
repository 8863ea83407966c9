#pragma once
// The times of a run that a run file leaves at 0 (sample interval, equilibration window and cap),
// from the mean free time of the start, and the energy flows between two counter readings.

#include "app/run_file/run_file.hpp"
#include "engine/counters.hpp"
#include "engine/observables/steady_state.hpp"
#include "engine/world_def.hpp"

namespace vg::app {

// Mean free time estimate of the start: lambda = 1 / (2 sqrt 2 rho sigma) (paper (C7), d = 2) over
// the speed scale of the driving (v0 of a sawtooth wall, sqrt(T0) of a thermal one, the peak speed
// 2 pi f A of a sinusoidal one).
double mean_free_time(const WorldDef& resolved);
// That speed scale: the largest of sqrt(T_initial) and the walls' speeds.
double driving_speed(const WorldDef& resolved);

// The run-control times a run file leaves at 0: a sample every quarter of a mean free time, windows
// of 50 of them, equilibration capped at 50 windows.
struct RunTimes {
    double tau, sample_interval, window, max_time;
};
RunTimes run_times(const RunFile& run, const WorldDef& resolved);

// The energy flows between two counter readings: net input from walls and driving, dissipation,
// and the gross exchange that scales their balance (steady_state.hpp).
obs::EnergyWindow energy_flows(double t_end, double mean_energy, const Counters& from, const Counters& to);

}  // namespace vg::app
