// The one-component figures of section III (Figs. 1-10): their studies, plots and claims.
#include <cmath>
#include <limits>

#include "app/reproduce/plot_helpers.hpp"
#include "app/reproduce/registry.hpp"

namespace vg::app::reproduce {
namespace {

using render::AxisScale;

constexpr const char* kHeight = "height y / L";

// ---- Fig. 3 ------------------------------------------------------------------------------------

ItemOutput build_fig3(const Inputs& in) {
    const PointData& p = study(in, "fig3").points.at(0);
    const Profile T = profile(p, "T"), Tx = profile(p, "Tx"), Ty = profile(p, "Ty"), A = profile(p, "A");
    ItemOutput out;
    PlotFile f;
    f.name = "fig03";
    f.figure.title = "Fig. 3: N = 500, eta0 = 0.04, alpha = 0.9, sawtooth walls (v0 = 1)";
    render::FigurePanel temps;
    temps.weight = 2.0f;
    temps.plot = plot("(a) temperatures", kHeight, "temperature / (m v0^2)");
    temps.plot.series.push_back(profile_series(Ty, "T_y", colour(3)));
    temps.plot.series.push_back(profile_series(T, "T = (T_x + T_y) / 2", kBlack));
    temps.plot.series.push_back(profile_series(Tx, "T_x", colour(0)));
    f.figure.panels.push_back(std::move(temps));
    render::FigurePanel aniso;
    aniso.plot = plot("(b) anisotropy (the paper's inset)", kHeight, "A = (T_y - T_x) / (2 T)");
    aniso.plot.series.push_back(profile_series(A, "A", colour(2)));
    f.figure.panels.push_back(std::move(aniso));
    out.plots.push_back(std::move(f));

    // The slices next to the walls hold few disk centres; 0.02 L keeps them but not the empty ones.
    out.claims.push_back(stated(check_above(Ty, T, 0.0, 1.0, 2.0, "T_y", "T"), "T_y > T at every height"));
    out.claims.push_back(stated(check_above(T, Tx, 0.0, 1.0, 2.0, "T", "T_x"), "T > T_x at every height"));
    out.claims.push_back(stated(check_walls_vs_middle(A, 0.1, 0.4, 0.6, 3.0, +1, "A"),
                                "the anisotropy A is larger at the boundaries"));
    out.claims.push_back(
        stated(check_plateau(A, 0.3, 0.1, 0.1, "A"), "A reaches a plateau in the middle of the slab"));
    return out;
}

// ---- Fig. 8 ------------------------------------------------------------------------------------

// The paper says the alpha_1d^-2 tail holds "irrespective of alpha, alpha^t and density"; its caption
// gives no parameters (its MD curve is the paper's gas, nominal alpha close to 0.9).

// One study per curve (a zipped sweep cannot repeat a value): name and legend.
const std::vector<std::pair<std::string, std::string>> kFig8Curves = {
    {"fig8", "alpha 0.9, smooth, eta0 0.04"},
    {"fig8-alpha0.8", "alpha 0.8, smooth, eta0 0.04"},
    {"fig8-rough", "alpha 0.9, alpha_t 0, eta0 0.04"},
    {"fig8-dilute", "alpha 0.9, smooth, eta0 0.015"}};

ItemOutput build_fig8(const Inputs& in) {
    ItemOutput out;
    PlotFile f;
    f.name = "fig08";
    f.figure.title = "Fig. 8: mu(alpha_1d), N = 500, sawtooth walls";
    render::FigurePanel lin, tail;
    lin.weight = 1.2f;
    lin.plot = plot("(a) mu(alpha_1d), eq. (9)", "alpha_1d", "mu(alpha_1d)");
    lin.plot.x.min = -2.0;
    lin.plot.x.max = 4.0;
    tail.plot = plot("(b) tail alpha_1d > 1 (log-log) with the alpha_1d^-2 line", "alpha_1d", "mu(alpha_1d)",
                     AxisScale::Log, AxisScale::Log);
    std::vector<double> p_values, p_errors;
    std::vector<std::string> names;
    double c2 = std::numeric_limits<double>::quiet_NaN();
    std::vector<double> tail_x;
    for (std::size_t k = 0; k < kFig8Curves.size(); ++k) {
        const PointData& p = study(in, kFig8Curves[k].first).points.at(0);
        const std::string& label = kFig8Curves[k].second;
        if (const ResultTable* t = table(p, "distributions/alpha1d.csv")) {
            render::Series m = clip_x(column_series(*t, "mu", label, colour(k)), -2.0, 4.0);
            m.markers = false;
            lin.plot.series.push_back(std::move(m));
        }
        if (const ResultTable* t = table(p, "distributions/alpha1d_tail.csv")) {
            render::Series m = column_series(*t, "mu", label, colour(k));
            m.line = false;
            if (k == 0) {
                // The -2 line through the first curve: C = mean of mu alpha^2 over its tail points.
                double sum = 0;
                int n = 0;
                for (std::size_t i = 0; i < m.x.size(); ++i) {
                    if (!(m.y[i] > 0)) continue;
                    sum += m.y[i] * m.x[i] * m.x[i];
                    ++n;
                }
                if (n > 0) c2 = sum / n;
                tail_x = m.x;
            }
            tail.plot.series.push_back(std::move(m));
        }
        const auto [pv, pe] = summary_value(p, "/alpha1d/tail_exponent");
        double err = pe;
        if (!std::isfinite(err) && p.summary.contains("alpha1d"))
            err = p.summary["alpha1d"].value("tail_exponent_error", std::numeric_limits<double>::quiet_NaN());
        p_values.push_back(pv);
        p_errors.push_back(err);
        names.push_back(label);
        const auto frac = summary_value(p, "/alpha1d/fraction_above_1").first;
        out.claims.push_back(stated(check_between(frac, 0.1, 1.0, "fraction of collisions with alpha_1d > 1"),
                                    "mu(alpha_1d) is broad, with values above 1 (" + label + ")"));
        out.claims.push_back(
            stated(check_near(pv, err, -2.0, 0.1, 2.0, "fitted tail exponent of mu(alpha_1d) on [2, 50]"),
                   "mu(alpha_1d) has an alpha_1d^-2 tail for alpha_1d > 1 (" + label + ")"));
    }
    if (std::isfinite(c2) && !tail_x.empty()) {
        std::vector<double> y;
        for (double a : tail_x) y.push_back(c2 / (a * a));
        tail.plot.series.push_back(curve(tail_x, y, "C alpha_1d^-2", kBlack, true));
    }
    out.claims.push_back(stated(check_all_close(p_values, p_errors, 0.1, 2.0, names),
                                "the tail is the same whatever alpha, alpha^t and the density"));
    f.figure.panels.push_back(std::move(lin));
    f.figure.panels.push_back(std::move(tail));
    out.plots.push_back(std::move(f));
    out.notes =
        "The caption gives no parameters; the curves are the paper's gas (N = 500, eta0 = 0.04, alpha = "
        "0.9, smooth) and one change of each parameter the text names: alpha = 0.8, alpha_t = 0 (rough), "
        "eta0 = 0.015. The exponent is the least-squares slope of log mu against log alpha_1d on log bins "
        "over [2, 50] (observables.tail_range). The experimental data of Feitosa and Menon are not "
        "available here and are not drawn.";
    return out;
}

}  // namespace

void add_mono_items(std::vector<Item>& items) {
    {
        Item it;
        it.id = "fig3";
        it.title = "Fig. 3: temperature profiles and anisotropy";
        it.caption =
            "Temperature profile for alpha = 0.9 and eta0 = 4%. The horizontal temperature T_x, "
            "vertical temperature T_y, and the total temperature T = (T_x + T_y)/2 are shown. The "
            "inset shows the anisotropy factor A = (T_y - T_x)/(2T) as a function of height.";
        Study s;
        s.name = "fig3";
        s.preset = "fig03_temperature_anisotropy";
        s.replicas = 4;
        s.quick_replicas = 3;
        it.studies.push_back(s);
        it.build = build_fig3;
        items.push_back(std::move(it));
    }
    {
        Item it;
        it.id = "fig8";
        it.title = "Fig. 8: distribution of the effective restitution coefficient alpha_1d";
        it.caption =
            "Probability distribution function of effective one-dimensional restitution coefficients "
            "alpha_1d. The MD results are compared to the experimental measures of Feitosa and Menon "
            "on steel and glass samples (nominal restitution coefficient close to 0.9).";
        const char* const changes[] = {"", "restitution.alpha=0.8", "restitution.alpha_t=0.0", "eta0=0.015"};
        for (std::size_t k = 0; k < kFig8Curves.size(); ++k) {
            Study s;
            s.name = kFig8Curves[k].first;
            s.preset = "fig08_alpha1d";
            if (*changes[k]) s.vary = {changes[k]};
            s.replicas = 4;
            s.quick_replicas = 3;
            it.studies.push_back(s);
        }
        it.build = build_fig8;
        items.push_back(std::move(it));
    }
}

}  // namespace vg::app::reproduce
