#include "app/render/live_observables.hpp"

#include <cmath>

#include "app/observable_configs.hpp"
#include "render/draw/obs_plots.hpp"

namespace vg::app {

LiveObservables::LiveObservables(const RunFile& run, const World& world, const Snapshot& first)
    : profiles_(profile_config(run, world, first)),
      pdfs_(velocity_pdf_config(run, world, first)),
      restitution_(restitution_config(run)),
      eta0_(packing_fraction(world.definition())) {
    profiles_.start(first.time);
}

render::PlotPanels LiveObservables::panels(double t) {
    const obs::Profiles p = profiles_.profiles(t);
    if (p.samples > 0) {
        obs::TemperatureField field = obs::temperature_field(p);
        // Slices nobody has visited yet have no temperature: use the wall unit there.
        for (auto* v : {&field.tx, &field.ty, &field.tr, &field.t_total}) {
            for (double& x : *v) {
                if (!(x > 0) || !std::isfinite(x)) x = 1.0;
            }
        }
        pdfs_.set_field(field);
        restitution_.set_field(field);
    }
    const obs::PdfTable cx = pdfs_.cx();
    const obs::PdfTable mu = restitution_.alpha1d();
    return render::observable_panels(p, eta0_, &cx, &mu);
}

}  // namespace vg::app
