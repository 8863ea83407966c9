#pragma once
// The plots of `vibrogas render TRAJ.h5`: running averages over the stored frames of what a
// snapshot alone measures — density, T, Tx, Ty, A (and gamma for mixtures), P_yy from the
// equation of state, and P(c_x). Left out, because they need the collisions between frames, which
// a trajectory does not hold: the measured P_yy (its collisional virial) and mu(alpha_1d).
// The averages sample each stored frame once (a live render samples 4 times per frame), so they
// are noisier than a live render's, never different in kind.

#include "app/trajectory/trajectory_reader.hpp"
#include "engine/observables/profiles.hpp"
#include "engine/observables/velocity_pdfs.hpp"
#include "render/draw/plot.hpp"

namespace vg::app {

class TrajectoryPlots {
  public:
    // Slices, regions and PDF settings from the run file stored in the trajectory; `first` is the
    // first frame rendered.
    TrajectoryPlots(const TrajectoryReader& reader, const Snapshot& first);

    void sample(const Snapshot& s) {
        profiles_.sample(s);
        pdfs_.sample(s);
    }
    render::PlotPanels panels(double t);

  private:
    obs::ProfileAccumulator profiles_;
    obs::VelocityPdfAccumulator pdfs_;
    double eta0_;
};

}  // namespace vg::app
