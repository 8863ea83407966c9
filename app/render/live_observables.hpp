#pragma once
// The running observables of `vibrogas render`, owned and fed by the engine thread: profiles,
// velocity distributions and effective restitution since the first frame, turned into the live
// plot panels of each frame.

#include "app/run_file/run_file.hpp"
#include "engine/observables/profiles.hpp"
#include "engine/observables/restitution.hpp"
#include "engine/observables/velocity_pdfs.hpp"
#include "engine/snapshot.hpp"
#include "engine/world.hpp"
#include "render/draw/plot.hpp"

namespace vg::app {

// What one tick of the engine thread hands the renderer.
struct LiveFrame {
    Snapshot snapshot;
    render::PlotPanels plots;
    // Pair collisions per disk per unit simulated time since the first frame (2 per collision, one
    // for each disk); < 0 on the first frame. Simulated time only: two renders give the same bits.
    double collision_frequency = -1.0;
};

class LiveObservables {
  public:
    LiveObservables(const RunFile& run, const World& world, const Snapshot& first);

    obs::ProfileAccumulator& profiles() { return profiles_; }
    obs::RestitutionAccumulator& restitution() { return restitution_; }

    void sample(const Snapshot& s) {
        profiles_.sample(s);
        pdfs_.sample(s);
    }

    // The panels at time t: profiles so far, P(c_x) and mu(alpha_1d) rescaled by the profile so far.
    render::PlotPanels panels(double t);

  private:
    obs::ProfileAccumulator profiles_;
    obs::VelocityPdfAccumulator pdfs_;
    obs::RestitutionAccumulator restitution_;
    double eta0_;
};

}  // namespace vg::app
