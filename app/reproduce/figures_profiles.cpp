// The height profiles of section III (Figs. 1, 2, 4, 5): density and temperature, the pressure of
// eq. (7), and the hydrodynamic fit of eq. (8).
#include <cmath>

#include "app/reproduce/plot_helpers.hpp"
#include "app/reproduce/registry.hpp"
#include "engine/observables/hydro_fit.hpp"

namespace vg::app::reproduce {
namespace {

constexpr const char* kHeight = "height y / L";

std::string label_of(const PointData& p) {
    std::string s;
    for (const auto& [k, v] : p.values) {
        const auto dot = k.rfind('.');
        s += (s.empty() ? "" : ", ") + (dot == std::string::npos ? k : k.substr(dot + 1)) + " " + v;
    }
    return s.empty() ? "base" : s;
}

// Both walls' claims for every curve of a study: density lower, temperature higher at the walls.
void wall_claims(const StudyData& s, ItemOutput& out) {
    for (const PointData& p : s.points) {
        out.claims.push_back(
            stated(check_walls_vs_middle(profile(p, "eta_over_eta0"), 0.1, 0.4, 0.6, 3, -1, "eta/eta0"),
                   "the density is lower near the walls (" + label_of(p) + ")"));
        out.claims.push_back(stated(check_walls_vs_middle(profile(p, "T"), 0.1, 0.4, 0.6, 3, +1, "T"),
                                    "the temperature is higher near the walls (" + label_of(p) + ")"));
    }
}

// ---- Fig. 1 ------------------------------------------------------------------------------------

ItemOutput build_fig1(const Inputs& in) {
    const StudyData& s = study(in, "fig1");
    ItemOutput out;
    PlotFile f;
    f.name = "fig01";
    f.figure.title = "Fig. 1: density profiles, N = 500, sawtooth walls (v0 = 1), smooth disks";
    render::FigurePanel dens, temp;
    dens.weight = 1.6f;
    dens.plot = plot("(a)", kHeight, "eta(y) / eta0");
    temp.plot = plot("(b) not in the paper's figure", kHeight, "T / (m v0^2)");
    for (std::size_t k = 0; k < s.points.size(); ++k) {
        const PointData& p = s.points[k];
        const bool dense = point_value(p, "eta0") == "0.04";
        render::Series d = profile_series(profile(p, "eta_over_eta0"), label_of(p), colour(k), !dense);
        dens.plot.series.push_back(d);
        temp.plot.series.push_back(profile_series(profile(p, "T"), label_of(p), colour(k), !dense));
    }
    f.figure.panels.push_back(std::move(dens));
    f.figure.panels.push_back(std::move(temp));
    out.plots.push_back(std::move(f));
    wall_claims(s, out);
    // Points: alpha in {0.9, 0.8} x eta0 in {0.015, 0.04}, eta0 fastest.
    auto h = [&](std::size_t k) { return heterogeneity(profile(s.points.at(k), "rho")); };
    const char* alphas[] = {"0.9", "0.8"};
    for (std::size_t a = 0; a < 2; ++a) {
        const MeanError lo = h(2 * a), hi = h(2 * a + 1);
        out.claims.push_back(stated(
            check_monotonic({lo.mean, hi.mean}, {lo.error, hi.error}, true, 2, {"eta0 0.015", "eta0 0.04"}),
            std::string("the profile is more heterogeneous at the higher density (alpha ") + alphas[a] +
                "; heterogeneity = mid-cell / wall-layer density)"));
    }
    const char* etas[] = {"0.015", "0.04"};
    for (std::size_t e = 0; e < 2; ++e) {
        const MeanError hi_alpha = h(e), lo_alpha = h(2 + e);
        out.claims.push_back(stated(
            check_monotonic({hi_alpha.mean, lo_alpha.mean}, {hi_alpha.error, lo_alpha.error}, true, 2,
                            {"alpha 0.9", "alpha 0.8"}),
            std::string("the profile is more heterogeneous at the lower alpha (eta0 ") + etas[e] + ")"));
    }
    out.notes =
        "The caption says 'two normal inelasticities' without their values: alpha = 0.9 and 0.8 were "
        "chosen (the values of Fig. 7). Symbols: eta0 = 0.015; lines: eta0 = 0.04, as in the paper.";
    return out;
}

// ---- Fig. 2 ------------------------------------------------------------------------------------

ItemOutput build_fig2(const Inputs& in) {
    const StudyData& s = study(in, "fig2");
    ItemOutput out;
    PlotFile f;
    f.name = "fig02";
    f.figure.title = "Fig. 2: N = 500, eta0 = 0.015, alpha = 0.9, sawtooth walls, varying alpha_t";
    render::FigurePanel dens, temp;
    dens.plot = plot("(a) density (upward curves)", kHeight, "eta(y) / eta0");
    temp.plot = plot("(b) temperature (downward curves)", kHeight, "T / (m v0^2)");
    std::vector<double> t_mid, t_err;
    std::vector<std::string> names;
    for (std::size_t k = 0; k < s.points.size(); ++k) {
        const PointData& p = s.points[k];
        const std::string label = "alpha_t " + point_value(p, "restitution.alpha_t");
        dens.plot.series.push_back(profile_series(profile(p, "eta_over_eta0"), label, colour(k)));
        temp.plot.series.push_back(profile_series(profile(p, "T"), label, colour(k)));
        const auto [t, e] = summary_value(p, "/mid_cell/T");
        t_mid.push_back(t);
        t_err.push_back(e);
        names.push_back(label);
    }
    f.figure.panels.push_back(std::move(dens));
    f.figure.panels.push_back(std::move(temp));
    out.plots.push_back(std::move(f));
    wall_claims(s, out);
    out.claims.push_back(stated(check_monotonic(t_mid, t_err, false, 2, names),
                                "as alpha_t increases the (mid-cell) temperature decreases"));
    const MeanError first = heterogeneity(profile(s.points.front(), "rho"));
    const MeanError last = heterogeneity(profile(s.points.back(), "rho"));
    out.claims.push_back(stated(check_monotonic({first.mean, last.mean}, {first.error, last.error}, true, 2,
                                                {names.front(), names.back()}),
                                "the density profile becomes slightly more peaked as alpha_t increases "
                                "(heterogeneity = mid-cell / wall-layer density, the extreme alpha_t)"));
    return out;
}

// ---- Fig. 4 ------------------------------------------------------------------------------------

ItemOutput build_fig4(const Inputs& in) {
    const StudyData& s = study(in, "fig4");
    ItemOutput out;
    PlotFile f;
    f.name = "fig04";
    f.figure.title = "Fig. 4: pressure from eq. (7), eta0 = 0.04, N = 500, sawtooth walls";
    render::FigurePanel a, b;
    a.plot = plot("(a) symbols: rho T [1 + (1 + alpha) eta chi]; lines: rho T", kHeight, "P");
    b.plot = plot("(b) the same with T_y: P_yy", kHeight, "P_yy");
    for (std::size_t k = 0; k < s.points.size(); ++k) {
        const PointData& p = s.points[k];
        const std::string label = label_of(p);
        a.plot.series.push_back(profile_series(profile(p, "P_eos"), label + ", eq. (7)", colour(k)));
        a.plot.series.push_back(profile_series(profile(p, "P_ideal"), label + ", ideal", colour(k), false));
        b.plot.series.push_back(profile_series(profile(p, "P_yy_eos"), label + ", eq. (7)", colour(k)));
        b.plot.series.push_back(
            profile_series(profile(p, "P_yy_ideal"), label + ", ideal", colour(k), false));
        const Profile eos_yy = profile(p, "P_yy_eos"), ideal_yy = profile(p, "P_yy_ideal");
        out.claims.push_back(
            stated(check_flat(eos_yy, 0.05, 0.95, 0.01, "P_yy from eq. (7) with T_y"),
                   "with T_y and the Enskog term P_yy is flat across the whole cell (" + label + ")"));
        out.claims.push_back(stated(check_less_flat(ideal_yy, eos_yy, 0.05, 0.95, 2.0, "rho T_y", "eq. (7)"),
                                    "with the ideal part alone P_yy is less flat (" + label + ")"));
        out.claims.push_back(
            stated(check_walls_vs_middle(profile(p, "P_eos"), 0.1, 0.4, 0.6, 3, -1, "P (total T)"),
                   "with the total T, the pressure decreases in the boundary layers (" + label + ")"));
    }
    f.figure.panels.push_back(std::move(a));
    f.figure.panels.push_back(std::move(b));
    out.plots.push_back(std::move(f));
    out.notes =
        "The caption names 'three situations' at eta0 = 0.04 without saying which: alpha = 0.95, 0.9 and "
        "0.8 were chosen. 'Flat': the rms deviation from the mean beyond the error bars is below 1% of "
        "the mean over 0.05-0.95 L (the slices at the walls hold the layer no centre reaches, and read low); "
        "'less flat': that deviation at least twice eq. (7)'s.";
    return out;
}

// ---- Fig. 5 ------------------------------------------------------------------------------------

ItemOutput build_fig5(const Inputs& in) {
    const StudyData& s = study(in, "fig5");
    ItemOutput out;
    PlotFile f;
    f.name = "fig05";
    f.figure.title =
        "Fig. 5: T(y)/T0 and eq. (8) fitted with xi_m (fit window 0.5-0.8 L), N = 500, alpha = 0.9";
    render::FigurePanel a;
    a.plot = plot("", kHeight, "T(y) / T0");
    std::vector<double> rms;
    std::vector<std::string> names;
    for (std::size_t k = 0; k < s.points.size(); ++k) {
        const PointData& p = s.points[k];
        const std::string label = label_of(p);
        const double xi = summary_value(p, "/eq8_fit/xi_m").first;
        const double t0 = summary_value(p, "/eq8_fit/T0").first;
        Profile t = profile(p, "T");
        for (std::size_t i = 0; i < t.value.size(); ++i) {
            t.value[i] /= t0;
            t.error[i] /= t0;
        }
        a.plot.series.push_back(profile_series(t, label + " (MD)", colour(k)));
        a.plot.series.back().line = false;
        std::vector<double> yf, tf;
        for (double y = 0.5; y <= 0.8 + 1e-9; y += 0.01) {
            yf.push_back(y);
            tf.push_back(obs::eq8_temperature_ratio(y, xi));
        }
        a.plot.series.push_back(curve(yf, tf, label + ": eq. (8), xi_m = " + num(xi), colour(k)));
        std::vector<double> res, err;
        for (std::size_t i = 0; i < t.y.size(); ++i) {
            if (t.y[i] < 0.5 || t.y[i] > 0.8) continue;
            res.push_back(t.value[i] - obs::eq8_temperature_ratio(t.y[i], xi));
            err.push_back(t.error[i]);
        }
        const double r = excess_rms(res, err);
        // The same curve against the data over 0.1-0.9 L: how far eq. (8) carries beyond its window.
        std::vector<double> wide, wide_err;
        for (std::size_t i = 0; i < t.y.size(); ++i) {
            if (t.y[i] < 0.1 || t.y[i] > 0.9) continue;
            wide.push_back(t.value[i] - obs::eq8_temperature_ratio(t.y[i], xi));
            wide_err.push_back(t.error[i]);
        }
        rms.push_back(excess_rms(wide, wide_err));
        names.push_back(label);
        out.claims.push_back(
            stated(check_between(r, 0, 0.02, "rms of T/T0 - eq. (8) beyond the error bars over 0.5-0.8 L"),
                   "eq. (8) fits T(y)/T0 with one parameter xi_m (" + label + ")"));
    }
    f.figure.panels.push_back(std::move(a));
    out.plots.push_back(std::move(f));
    if (rms.size() >= 2)
        out.claims.push_back(stated(
            check_monotonic({rms.front(), rms.back()}, {0.0, 0.0}, true, 0, {names.front(), names.back()}),
            "the agreement is better at lower density (rms of T/T0 - eq. (8) beyond the error bars over "
            "0.1-0.9 L, "
            "the fit of 0.5-0.8 L extended)"));
    out.notes =
        "T0 is fitted together with xi_m (the paper does not say how it sets T0; README, Physics). The "
        "caption "
        "gives no parameters: eta0 = 0.015 and 0.04 at alpha = 0.9 were chosen, the paper's two densities.";
    return out;
}

}  // namespace

void add_profile_items(std::vector<Item>& items) {
    items.push_back(
        {"fig1",
         "Fig. 1: density profiles for two inelasticities and two densities",
         "Density profiles for two normal inelasticities and two densities. In all cases N = 500. The "
         "symbols correspond to the smallest density (eta0 = 0.015) and the lines to a higher density "
         "(eta0 = 0.04). The ratio eta(y)/eta0 is also rho(y)/rho0.",
         {study_of("fig1", "fig01_density_profiles", {"alpha=0.9,0.8", "eta0=0.015,0.04"})},
         build_fig1});
    items.push_back(
        {"fig2",
         "Fig. 2: density and temperature profiles for several tangential restitutions",
         "Density profiles eta(y)/eta0 (upward curves) and temperature profiles (downward curves) for "
         "alpha = 0.9 and different tangential restitutions (N = 500, eta0 = 0.015). From top to bottom "
         "for T(y) and from bottom to top for the density: alpha_t = -1, -0.8, -0.5, 0.2.",
         {study_of("fig2", "fig02_tangential_restitution", {"restitution.alpha_t=-1.0,-0.8,-0.5,0.2"})},
         build_fig2});
    items.push_back(
        {"fig4",
         "Fig. 4: the pressure of eq. (7) with T and with T_y",
         "(a) Symbols: P = rho T [1 + (1 + alpha) eta chi], T the total temperature; lines: the ideal "
         "part rho T. For the three situations the mean density is eta0 = 0.04. (b) The same with T_y "
         "instead of T: the yy component of the pressure tensor.",
         {study_of("fig4", "fig04_pressure", {"alpha=0.95,0.9,0.8"})},
         build_fig4});
    items.push_back(
        {"fig5",
         "Fig. 5: fits of the temperature profiles with eq. (8)",
         "Fits of the temperature profiles measured in MD with the analytical expression (8). The fits "
         "are continuous curves, the symbols the MD measures. The fits are restricted to L/2 <= y <= 0.8 L.",
         {study_of("fig5", "fig05_hydrodynamic_fit", {"eta0=0.015,0.04"})},
         build_fig5});
}

}  // namespace vg::app::reproduce
