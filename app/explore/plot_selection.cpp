// The plot names of the explorer's `plot NAME on|off` against the panels of render/obs_plots.cpp.
#include "app/explore/explorer_state.hpp"

namespace vg::app::explore {

bool is_plot(const render::PlotData& p, const std::string& name) {
    const std::string& x = p.x.label;
    if (name == "eta") return x == "eta/eta0";
    if (name == "T") return x == "T, Tx, Ty";
    if (name == "A") return x == "A";
    if (name == "gamma") return x == "gamma";
    if (name == "Pyy") return x == "P_yy";
    if (name == "cx") return p.title.rfind("P(c_x)", 0) == 0;
    if (name == "mu") return p.title == "mu(alpha_1d)";
    return false;
}

render::PlotPanels shown_plots(const render::PlotPanels& all, const std::set<std::string>& off) {
    auto keep = [&](const render::PlotData& p) {
        for (const std::string& name : off)
            if (is_plot(p, name)) return false;
        return true;
    };
    render::PlotPanels out;
    for (const auto& p : all.profiles)
        if (keep(p)) out.profiles.push_back(p);
    for (const auto& p : all.others)
        if (keep(p)) out.others.push_back(p);
    return out;
}

}  // namespace vg::app::explore
