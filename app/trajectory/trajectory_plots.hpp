#pragma once
// The plots of `vibrogas render TRAJ.h5`: running averages over the stored frames of what a
// snapshot alone measures — density, T, Tx, Ty, A (and gamma for mixtures), P_yy from the
// equation of state, and P(c_x) — with the slices and regions of the run file stored in the
// trajectory. The collisions between frames are not stored, so the measured P_yy and mu(alpha_1d)
// are left out (LiveObservables without a world). The averages sample each stored frame once (a
// live render samples 4 times per frame), so they are noisier than a live render's, never
// different in kind.

#include <memory>

#include "app/render/live_observables.hpp"
#include "app/trajectory/trajectory_reader.hpp"

namespace vg::app {

// `first` is the first frame rendered.
std::unique_ptr<LiveObservables> trajectory_plots(const TrajectoryReader& reader, const Snapshot& first);

}  // namespace vg::app
