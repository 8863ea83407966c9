#include "render/draw/obs_plots.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace vg::render {
namespace {

Series profile_series(const obs::Profiles& p, const obs::Column& c, const std::string& label,
                      const std::vector<double>& weight, double divide = 1.0, bool markers = false,
                      bool dashed = false) {
    Series s;
    s.weight = weight;
    s.label = label;
    s.y = p.y;
    s.x.reserve(c.value.size());
    for (double v : c.value) s.x.push_back(v / divide);
    s.markers = markers;
    s.dashed = dashed;
    return s;
}

// What each slice holds: rho (the number density), or for `rarest` the smallest of the species'
// densities (gamma, a ratio of two species' temperatures, is as good as its rarer species).
std::vector<double> slice_weights(const obs::Profiles& p, bool rarest) {
    std::vector<double> w;
    if (rarest) {
        for (const std::string& name : p.species_names) {
            const obs::Column* c = p.find("rho_" + name);
            if (c == nullptr) continue;
            if (w.empty()) {
                w = c->value;
            } else {
                for (std::size_t b = 0; b < w.size() && b < c->value.size(); ++b)
                    w[b] = std::min(w[b], c->value[b]);
            }
        }
        if (!w.empty()) return w;
    }
    if (const obs::Column* rho = p.find("rho")) return rho->value;
    return {};
}

// " (unit)", or nothing when no unit is stated.
std::string in(const std::string& unit) {
    return unit.empty() ? "" : " (" + unit + ")";
}

// mu(alpha_1d)'s x range: the central 99% of its probability (the tails beyond hold single
// collisions in bins of a few hundredths), a bin beyond, inside the table's bins (the run's
// alpha1d_range); the whole table before any collision.
std::pair<double, double> alpha1d_range(const std::vector<double>& x, const std::vector<double>& mu) {
    const double bin = x.size() > 1 ? x[1] - x[0] : 1.0;
    const double lo = x.front() - 0.5 * bin, hi = x.back() + 0.5 * bin;
    double total = 0;
    for (std::size_t k = 0; k < x.size() && k < mu.size(); ++k)
        if (mu[k] > 0) total += mu[k];
    if (!(total > 0)) return {lo, hi};
    double sum = 0;
    std::size_t first = x.size(), last = x.size();
    for (std::size_t k = 0; k < x.size() && k < mu.size(); ++k) {
        if (!(mu[k] > 0)) continue;
        sum += mu[k];
        if (first == x.size() && sum >= 0.005 * total) first = k;
        if (last == x.size() && sum >= 0.995 * total) last = k;
    }
    if (last == x.size()) last = x.size() - 1;  // (rounding)
    return {std::max(lo, x[first] - 1.5 * bin), std::min(hi, x[last] + 1.5 * bin)};
}

Axis linear(const std::string& label) {
    return Axis{label, AxisScale::Linear, {}, {}};
}
Axis from_zero(const std::string& label) {
    return Axis{label, AxisScale::Linear, 0.0, {}};
}
// An unlabelled log axis from `min` (the decades that hold data, not the empty far tails).
Axis log_from(double min) {
    return Axis{"", AxisScale::Log, min, {}};
}

}  // namespace

PlotUnits plot_units(WallKind bottom, WallKind top) {
    auto vibrating = [](WallKind k) { return k == WallKind::Sawtooth || k == WallKind::Sinusoidal; };
    if (vibrating(bottom) || vibrating(top)) return {"mv0^2"};
    if (bottom == WallKind::Thermal || top == WallKind::Thermal) return {"T0"};
    return {};
}

PlotPanels observable_panels(const obs::Profiles& p, double eta0, const obs::PdfTable* cx,
                             const obs::PdfTable* alpha1d, const PlotUnits& units) {
    PlotPanels panels;
    const Axis height = linear("y (sigma)");
    const std::string energy = in(units.energy);
    const std::string pressure = units.energy.empty() ? "" : in(units.energy + "/sigma^2");
    if (!p.empty()) {
        const std::vector<double> w = slice_weights(p, false);
        if (const obs::Column* eta = p.find("eta")) {
            panels.profiles.push_back(
                {"",
                 from_zero("eta/eta0"),
                 height,
                 {profile_series(p, *eta, "eta/eta0", w, eta0 > 0 ? eta0 : 1.0, true)}});
        }
        PlotData t{"", from_zero("T, Tx, Ty" + energy), height, {}};
        for (const char* name : {"T", "Tx", "Ty"}) {
            if (const obs::Column* c = p.find(name)) t.series.push_back(profile_series(p, *c, name, w));
        }
        if (!t.series.empty()) panels.profiles.push_back(std::move(t));
        if (const obs::Column* a = p.find("A")) {
            panels.profiles.push_back({"", linear("A"), height, {profile_series(p, *a, "A", w, 1.0, true)}});
        }
        if (p.species_names.size() > 1) {
            if (const obs::Column* g = p.find("gamma")) {
                const std::string ratio = "gamma = T_" + p.species_names[1] + "/T_" + p.species_names[0];
                panels.profiles.push_back(
                    {"",
                     linear(ratio),
                     height,
                     {profile_series(p, *g, "gamma", slice_weights(p, true), 1.0, true)}});
            }
        }
        PlotData pyy{"", linear("P_yy" + pressure), height, {}};
        if (const obs::Column* c = p.find("P_yy_measured"))
            pyy.series.push_back(profile_series(p, *c, "meas.", w));
        if (const obs::Column* c = p.find("P_yy_eos"))
            pyy.series.push_back(profile_series(p, *c, "EOS", w, 1.0, false, true));
        if (!pyy.series.empty()) panels.profiles.push_back(std::move(pyy));
    }
    if (cx != nullptr && !cx->x.empty()) {
        const std::string x = cx->x_name.empty() || cx->x_name == "c_x" ? "c_x = v_x/(Tx/m)^1/2" : cx->x_name;
        PlotData d{"P(c_x), bulk", linear(x), log_from(1e-4), {}};
        for (const obs::Column& c : cx->columns) {
            if (c.name == "P_all")
                d.series.push_back({"measured", cx->x, c.value, 0, false, true, false, {}});
            if (c.name == "gaussian")
                d.series.push_back({"Gaussian", cx->x, c.value, 0x555555, true, false, true, {}, {}, true});
        }
        if (!d.series.empty()) panels.others.push_back(std::move(d));
    }
    if (alpha1d != nullptr && !alpha1d->x.empty()) {
        constexpr double kFloor = 1e-3;  // the panel's log axis starts there
        const obs::Column* mu = nullptr;
        for (const obs::Column& c : alpha1d->columns)
            if (c.name == "mu") mu = &c;
        if (mu != nullptr) {
            const auto [lo, hi] = alpha1d_range(alpha1d->x, mu->value);
            const std::string x = alpha1d->x_name.empty() || alpha1d->x_name == "alpha_1d"
                                      ? "alpha_1d = -v'_12,x/v_12,x"
                                      : alpha1d->x_name;
            PlotData d{
                "mu(alpha_1d): 1-D restitution", Axis{x, AxisScale::Linear, lo, hi}, log_from(kFloor), {}};
            d.series.push_back({"", alpha1d->x, mu->value, 0, true, false, false, {}});
            panels.others.push_back(std::move(d));
        }
    }
    return panels;
}

std::string averaging_span(double t0, double t1, std::size_t samples) {
    auto time = [](double t) {
        char buf[32];
        std::snprintf(buf, sizeof buf, std::fabs(t) >= 1e4 ? "%.0f" : "%.4g", t);
        return std::string(buf);
    };
    std::string a = time(t0), b = time(t1);
    // A short span late in a run ("t = 1005..1005") gets the decimals that tell its ends apart.
    const int mag = t1 != 0.0 ? static_cast<int>(std::floor(std::log10(std::fabs(t1)))) : 0;
    for (int decimals = std::max(0, 3 - mag) + 1; a == b && t0 != t1 && decimals <= 9; ++decimals) {
        char buf[2][48];
        std::snprintf(buf[0], sizeof buf[0], "%.*f", decimals, t0);
        std::snprintf(buf[1], sizeof buf[1], "%.*f", decimals, t1);
        a = buf[0], b = buf[1];
    }
    return "t = " + a + ".." + b + ", " + std::to_string(samples) + (samples == 1 ? " sample" : " samples");
}

void set_span(PlotPanels& panels, const std::string& span) {
    for (auto* list : {&panels.profiles, &panels.others}) {
        for (PlotData& p : *list) p.span = span;
    }
}

}  // namespace vg::render
