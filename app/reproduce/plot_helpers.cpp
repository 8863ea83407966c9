#include "app/reproduce/plot_helpers.hpp"

#include <array>
#include <cmath>
#include <stdexcept>

namespace vg::app::reproduce {

std::uint32_t colour(std::size_t k) {
    // tab10 (assets/colourmaps/tab10.csv), the renderer's categorical palette.
    static constexpr std::array<std::uint32_t, 10> kTab10 = {
        0x1f77b4, 0xff7f0e, 0x2ca02c, 0xd62728, 0x9467bd, 0x8c564b, 0xe377c2, 0x7f7f7f, 0xbcbd22, 0x17becf};
    return kTab10[k % kTab10.size()];
}

Claim stated(Claim c, std::string statement) {
    c.statement = std::move(statement);
    return c;
}

Study study_of(const std::string& name, const std::string& preset, std::vector<std::string> vary) {
    Study s;
    s.name = name;
    s.preset = preset;
    s.vary = std::move(vary);
    s.replicas = 4;
    s.quick_replicas = 3;  // an error bar from 1 degree of freedom is too rough for the claims
    return s;
}

MeanError heterogeneity(const Profile& rho) {
    Profile outer;
    for (std::size_t i = 0; i < rho.y.size(); ++i) {
        if (rho.y[i] >= 0.1 && rho.y[i] <= 0.9) continue;
        if (!(rho.value[i] > 0)) continue;  // the layers no centre reaches
        outer.y.push_back(0);
        outer.value.push_back(rho.value[i]);
        outer.error.push_back(rho.error[i]);
    }
    const MeanError w = region_mean(outer, 0, 0), m = region_mean(rho, 0.4, 0.6);
    const double h = m.mean / w.mean;
    return {h, h * std::hypot(m.error / m.mean, w.error / w.mean)};
}

const ResultTable& need(const PointData& p, const std::string& file) {
    const ResultTable* t = table(p, file);
    if (t == nullptr) throw std::runtime_error(file + " is missing in " + p.folder);
    return *t;
}

render::Series profile_series(const Profile& p, const std::string& label, std::uint32_t c, bool markers) {
    render::Series s;
    s.label = label;
    s.x = p.y;
    s.y = p.value;
    s.y_err = p.error;
    s.colour = c;
    s.markers = markers;
    s.line = true;
    return s;
}

render::Series column_series(const ResultTable& t, const std::string& name, const std::string& label,
                             std::uint32_t c) {
    render::Series s;
    s.label = label;
    s.colour = c;
    s.markers = true;
    for (const auto& col : t.columns) {
        if (col.name != name) continue;
        s.x = t.x;
        s.y = col.value;
        s.y_err = col.error;
    }
    return s;
}

render::Series curve(std::vector<double> x, std::vector<double> y, const std::string& label, std::uint32_t c,
                     bool dashed) {
    render::Series s;
    s.label = label;
    s.x = std::move(x);
    s.y = std::move(y);
    s.colour = c;
    s.dashed = dashed;
    return s;
}

render::Series clip_x(render::Series s, double lo, double hi) {
    render::Series out = s;
    out.x.clear();
    out.y.clear();
    out.y_err.clear();
    for (std::size_t i = 0; i < s.x.size(); ++i) {
        if (s.x[i] < lo || s.x[i] > hi) continue;
        out.x.push_back(s.x[i]);
        out.y.push_back(s.y[i]);
        if (i < s.y_err.size()) out.y_err.push_back(s.y_err[i]);
    }
    if (out.y_err.size() != out.y.size()) out.y_err.clear();
    return out;
}

render::PlotData plot(const std::string& title, const std::string& x_label, const std::string& y_label,
                      render::AxisScale x_scale, render::AxisScale y_scale) {
    render::PlotData p;
    p.title = title;
    p.x.label = x_label;
    p.x.scale = x_scale;
    p.y.label = y_label;
    p.y.scale = y_scale;
    return p;
}

}  // namespace vg::app::reproduce
