#include "app/observable_configs.hpp"

namespace vg::app {

obs::ProfileConfig profile_config(const ObservablesDef& o, const Snapshot& snapshot,
                                  const std::vector<double>& alpha) {
    obs::ProfileConfig c;
    c.bins = o.bins;
    c.lx = snapshot.lx;
    c.ly = snapshot.ly;
    c.periodic_y = snapshot.bottom == WallKind::Periodic;
    c.species = snapshot.species;
    c.alpha = alpha;
    c.regions = {{"mid_cell", o.mid_cell.first, o.mid_cell.second}, {"bulk", o.bulk.first, o.bulk.second}};
    return c;
}

obs::VelocityPdfConfig velocity_pdf_config(const ObservablesDef& o, const Snapshot& snapshot) {
    obs::VelocityPdfConfig c;
    c.ly = snapshot.ly;
    c.species = snapshot.species;
    c.bulk = o.bulk;
    c.cx_slices = o.cx_slices;
    c.cy_slices = o.cy_slices;
    c.bins = o.pdf_bins;
    c.range = o.pdf_range;
    return c;
}

obs::ProfileConfig profile_config(const RunFile& run, const World& world, const Snapshot& snapshot) {
    obs::ProfileConfig c = profile_config(run.observables, snapshot, world.definition().alpha);
    c.lx = world.lx();
    c.ly = world.ly();
    c.periodic_y = is_periodic_y(world.definition());
    return c;
}

obs::VelocityPdfConfig velocity_pdf_config(const RunFile& run, const World& world, const Snapshot& snapshot) {
    obs::VelocityPdfConfig c = velocity_pdf_config(run.observables, snapshot);
    c.ly = world.ly();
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
