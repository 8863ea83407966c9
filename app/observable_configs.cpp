#include "app/observable_configs.hpp"

namespace vg::app {

obs::ProfileConfig profile_config(const RunFile& run, const World& world, const Snapshot& snapshot) {
    obs::ProfileConfig c;
    c.bins = run.observables.bins;
    c.lx = world.lx();
    c.ly = world.ly();
    c.periodic_y = is_periodic_y(world.definition());
    c.species = snapshot.species;
    c.alpha = world.definition().alpha;
    c.regions = {{"mid_cell", run.observables.mid_cell.first, run.observables.mid_cell.second},
                 {"bulk", run.observables.bulk.first, run.observables.bulk.second}};
    return c;
}

obs::VelocityPdfConfig velocity_pdf_config(const RunFile& run, const World& world, const Snapshot& snapshot) {
    obs::VelocityPdfConfig c;
    c.ly = world.ly();
    c.species = snapshot.species;
    c.bulk = run.observables.bulk;
    c.cx_slices = run.observables.cx_slices;
    c.cy_slices = run.observables.cy_slices;
    c.bins = run.observables.pdf_bins;
    c.range = run.observables.pdf_range;
    return c;
}

obs::RestitutionConfig restitution_config(const RunFile& run) {
    obs::RestitutionConfig c;
    c.alpha1d_range = run.observables.alpha1d_range;
    c.tail_range = run.observables.tail_range;
    c.beta_range = run.observables.beta_range;
    c.gx = run.observables.gx;
    c.gx_halfwidth = run.observables.gx_halfwidth;
    return c;
}

}  // namespace vg::app
