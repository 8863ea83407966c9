#include "app/trajectory/trajectory_plots.hpp"

#include <cmath>
#include <nlohmann/json.hpp>
#include <numbers>

#include "app/run_file/run_file.hpp"
#include "render/draw/obs_plots.hpp"

namespace vg::app {

namespace {

// The run file's [observables] as stored in the trajectory (to_json), over the defaults.
ObservablesDef stored_observables(const TrajectoryReader& reader) {
    ObservablesDef o;
    const auto j = nlohmann::json::parse(reader.run_file_json(), nullptr, false);
    if (j.is_discarded() || !j.contains("observables") || !j["observables"].is_object()) return o;
    const auto& s = j["observables"];
    auto pair = [&](const char* key, std::pair<double, double>& p) {
        if (s.contains(key) && s[key].is_array() && s[key].size() == 2 && s[key][0].is_number() &&
            s[key][1].is_number())
            p = {s[key][0].get<double>(), s[key][1].get<double>()};
    };
    auto integer = [&](const char* key, int& v, int lo, int hi) {
        if (s.contains(key) && s[key].is_number_integer() && s[key].get<int>() >= lo &&
            s[key].get<int>() <= hi)
            v = s[key].get<int>();
    };
    integer("bins", o.bins, 1, 100000);
    integer("cx_slices", o.cx_slices, 1, 10000);
    integer("cy_slices", o.cy_slices, 1, 10000);
    integer("pdf_bins", o.pdf_bins, 1, 100000);
    if (s.contains("pdf_range") && s["pdf_range"].is_number() && s["pdf_range"].get<double>() > 0)
        o.pdf_range = s["pdf_range"].get<double>();
    pair("mid_cell", o.mid_cell);
    pair("bulk", o.bulk);
    return o;
}

obs::ProfileConfig profile_config(const TrajectoryReader& reader, const ObservablesDef& o,
                                  const Snapshot& s) {
    obs::ProfileConfig c;
    c.bins = o.bins;
    c.lx = s.lx;
    c.ly = s.ly;
    c.periodic_y = s.bottom == WallKind::Periodic;
    c.species = s.species;
    c.alpha = reader.alpha();
    c.regions = {{"mid_cell", o.mid_cell.first, o.mid_cell.second}, {"bulk", o.bulk.first, o.bulk.second}};
    return c;
}

obs::VelocityPdfConfig pdf_config(const ObservablesDef& o, const Snapshot& s) {
    obs::VelocityPdfConfig c;
    c.ly = s.ly;
    c.species = s.species;
    c.bulk = o.bulk;
    c.cx_slices = o.cx_slices;
    c.cy_slices = o.cy_slices;
    c.bins = o.pdf_bins;
    c.range = o.pdf_range;
    return c;
}

double eta_of(const Snapshot& s) {
    double area = 0.0;
    for (std::uint32_t k : s.species_of) area += std::numbers::pi * 0.25 * std::pow(s.species[k].diameter, 2);
    return area / (s.lx * s.ly);
}

}  // namespace

TrajectoryPlots::TrajectoryPlots(const TrajectoryReader& reader, const Snapshot& first)
    : profiles_(profile_config(reader, stored_observables(reader), first)),
      pdfs_(pdf_config(stored_observables(reader), first)),
      eta0_(eta_of(first)) {
    profiles_.start(first.time);
}

render::PlotPanels TrajectoryPlots::panels(double t) {
    obs::Profiles p = profiles_.profiles(t);
    // The measured P_yy needs the collisional virial of the collisions between frames: not stored.
    std::erase_if(p.columns, [](const obs::Column& c) { return c.name.starts_with("P_yy_measured"); });
    if (p.samples > 0) {
        obs::TemperatureField field = obs::temperature_field(p);
        for (auto* v : {&field.tx, &field.ty, &field.tr, &field.t_total}) {
            for (double& x : *v) {
                if (!(x > 0) || !std::isfinite(x)) x = 1.0;  // slices not visited yet
            }
        }
        pdfs_.set_field(field);
    }
    const obs::PdfTable cx = pdfs_.cx();
    return render::observable_panels(p, eta0_, &cx, nullptr);
}

}  // namespace vg::app
