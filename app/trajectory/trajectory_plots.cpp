#include "app/trajectory/trajectory_plots.hpp"

#include <cmath>
#include <nlohmann/json.hpp>
#include <numbers>

#include "app/run_file/run_file.hpp"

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

double eta_of(const Snapshot& s) {
    double area = 0.0;
    for (std::uint32_t k : s.species_of) area += std::numbers::pi * 0.25 * std::pow(s.species[k].diameter, 2);
    return area / (s.lx * s.ly);
}

}  // namespace

std::unique_ptr<LiveObservables> trajectory_plots(const TrajectoryReader& reader, const Snapshot& first) {
    return std::make_unique<LiveObservables>(stored_observables(reader), first, reader.alpha(),
                                             eta_of(first));
}

}  // namespace vg::app
