// The binary-mixture figures of section IV (Figs. 11-17): their studies, plots and claims.
// Species 1 is "heavy" (m1 = 3 m2 or 5 m2), species 2 "light"; gamma = T_2 / T_1.
#include <cmath>

#include "app/reproduce/plot_helpers.hpp"
#include "app/reproduce/registry.hpp"
#include "engine/observables/hydro_fit.hpp"

namespace vg::app::reproduce {
namespace {

using render::AxisScale;

constexpr const char* kHeight = "height y / L";
constexpr const char* kReverse = "restitution.alpha=[[0.7,0.8],[0.8,0.9]]";

const PointData& only(const Inputs& in, const std::string& name) {
    return study(in, name).points.at(0);
}

Study single(const std::string& name, const std::string& preset, std::vector<std::string> sets) {
    Study s = study_of(name, preset, {});
    s.sets = std::move(sets);
    return s;
}

std::pair<double, double> mid(const PointData& p, const char* key) {
    return summary_value(p, std::string("/") + key);
}

Profile scaled(Profile p, double factor) {
    for (double& v : p.value) v *= factor;
    for (double& e : p.error) e *= factor;
    return p;
}

// gamma < 1 by 3 sigma, and gamma smaller at the walls than in the middle.
void gamma_claims(const PointData& p, const std::string& label, ItemOutput& out) {
    const auto [g, ge] = mid(p, "gamma");
    out.claims.push_back(stated(check_monotonic({g, 1.0}, {ge, 0.0}, true, 3, {"gamma", "1"}),
                                "gamma = T_2/T_1 < 1: the heavier species is hotter (" + label + ")"));
    out.claims.push_back(stated(check_walls_vs_middle(profile(p, "gamma"), 0.1, 0.4, 0.6, 3, -1, "gamma"),
                                "gamma rises from the walls to the centre (" + label + ")"));
}

// ---- Fig. 11 -----------------------------------------------------------------------------------

const std::vector<std::pair<std::string, std::string>> kFig11 = {
    {"fig11-upper", "eta0 0.015, 0.9;0.8;0.7, m1 = 5 m2"},
    {"fig11-middle", "eta0 0.04, 0.9;0.8;0.7, m1 = 3 m2"},
    {"fig11-lower", "eta0 0.04, 0.7;0.8;0.9, m1 = 3 m2"}};

ItemOutput build_fig11(const Inputs& in) {
    ItemOutput out;
    PlotFile f;
    f.name = "fig11";
    f.figure.title = "Fig. 11: eq. (11) (symbols) and the ideal part rho_1 T_1 + rho_2 T_2 (lines), N = 500";
    render::FigurePanel a, b;
    a.plot = plot("(a) total temperatures", kHeight, "P");
    b.plot = plot("(b) vertical temperatures: P_yy", kHeight, "P_yy");
    for (std::size_t k = 0; k < kFig11.size(); ++k) {
        const PointData& p = only(in, kFig11[k].first);
        const std::string& label = kFig11[k].second;
        a.plot.series.push_back(profile_series(profile(p, "P_eq11"), label, colour(k)));
        a.plot.series.push_back(profile_series(profile(p, "P_ideal"), "", colour(k), false));
        b.plot.series.push_back(profile_series(profile(p, "P_yy_eq11"), label, colour(k)));
        b.plot.series.push_back(profile_series(profile(p, "P_yy_ideal"), "", colour(k), false));
        out.claims.push_back(
            stated(check_flat(profile(p, "P_yy_eq11"), 0.05, 0.95, 0.01, "P_yy from eq. (11)"),
                   "with T_iy, eq. (11) gives a uniform P_yy in the whole system (" + label + ")"));
        out.claims.push_back(stated(check_less_flat(profile(p, "P_yy_ideal"), profile(p, "P_yy_eq11"), 0.05,
                                                    0.95, 2, "the ideal part", "eq. (11)"),
                                    "the Enskog (second virial) term is relevant (" + label + ")"));
        out.claims.push_back(
            stated(check_walls_vs_middle(profile(p, "P_eq11"), 0.1, 0.4, 0.6, 3, -1, "P (total T)"),
                   "with the total temperatures a boundary layer remains (" + label + ")"));
    }
    f.figure.panels.push_back(std::move(a));
    f.figure.panels.push_back(std::move(b));
    out.plots.push_back(std::move(f));
    out.notes =
        "alpha_t = 0 was chosen (the caption gives none). 'Flat' is the rms deviation beyond the error bars "
        "below 1% of the mean over 0.05-0.95 L, as for Fig. 4.";
    return out;
}

// ---- Fig. 12 -----------------------------------------------------------------------------------

ItemOutput build_fig12(const Inputs& in) {
    const PointData& p = only(in, "fig12");
    ItemOutput out;
    PlotFile f;
    f.name = "fig12";
    f.figure.title =
        "Fig. 12: T_1(y) (heavy, m1 = 3 m2) and T_2(y) with eq. (8) fitted over 0.5-0.8 L; eta0 0.015";
    render::FigurePanel a;
    a.plot = plot("", kHeight, "T_i / (m_2 v0^2)");
    std::vector<double> rms;
    std::size_t k = 0;
    for (const char* sp : {"heavy", "light"}) {
        const std::string base = std::string("/eq8_fit/species_") + sp;
        const double xi = summary_value(p, base + "/xi_m").first, t0 = summary_value(p, base + "/T0").first;
        const Profile t = profile(p, std::string("T_") + sp);
        a.plot.series.push_back(profile_series(t, std::string("T_") + sp + " (MD)", colour(k)));
        a.plot.series.back().line = false;
        std::vector<double> yf, tf, res, err;
        for (double y = 0.5; y <= 0.8 + 1e-9; y += 0.01) {
            yf.push_back(y);
            tf.push_back(t0 * obs::eq8_temperature_ratio(y, xi));
        }
        for (std::size_t i = 0; i < t.y.size(); ++i) {
            if (t.y[i] < 0.5 || t.y[i] > 0.8) continue;
            res.push_back((t.value[i] - t0 * obs::eq8_temperature_ratio(t.y[i], xi)) / t0);
            err.push_back(t.error[i] / t0);
        }
        rms.push_back(excess_rms(res, err));
        a.plot.series.push_back(curve(yf, tf, std::string("eq. (8), xi_m = ") + num(xi), colour(k)));
        ++k;
    }
    f.figure.panels.push_back(std::move(a));
    out.plots.push_back(std::move(f));
    out.claims.push_back(
        stated(check_between(rms[0], 0, 0.02, "rms of T_1/T0 - eq. (8) beyond the error bars, 0.5-0.8 L"),
               "the profile of the heavy species can be fitted by eq. (8)"));
    out.claims.push_back(
        stated(check_between(rms[1], 0, 0.02, "rms of T_2/T0 - eq. (8) beyond the error bars, 0.5-0.8 L"),
               "the profile of the light species can be fitted by eq. (8)"));
    const MeanError h1 = heterogeneity(profile(p, "rho_heavy")), h2 = heterogeneity(profile(p, "rho_light"));
    out.claims.push_back(
        stated(check_monotonic({h2.mean, h1.mean}, {h2.error, h1.error}, true, 2, {"light", "heavy"}),
               "the density of the lighter particles is more homogeneous (mid-cell / wall-layer density)"));
    out.notes =
        "The paper says the fit is much better for the lighter particles; with the fit window of Fig. 5 both "
        "fits are within the error bars here, so that comparison is left out. alpha_ij = 0.85, eta0 = 0.015, "
        "alpha_t = 0 were chosen (the caption gives only m1 = 3 m2).";
    return out;
}

// ---- Fig. 13 -----------------------------------------------------------------------------------

ItemOutput build_fig13(const Inputs& in) {
    const StudyData& s = study(in, "fig13");
    const PointData& x8 = only(in, "fig13-x8");
    ItemOutput out;
    PlotFile f;
    f.name = "fig13";
    f.figure.title = "Fig. 13: equimolar mixture, eta0 = 0.015, alpha_ij = 0.85, N = 500, alpha_t = 0";
    std::vector<double> g, ge;
    for (std::size_t k = 0; k < s.points.size(); ++k) {
        const PointData& p = s.points[k];
        const std::string m = point_value(p, "species[0].mass");
        const std::string label = "m1 = " + m.substr(0, m.find('.')) + " m2";
        render::FigurePanel panel;
        panel.plot =
            plot(k == 0 ? "(a) m1 = 3 m2" : "(b) m1 = 5 m2", kHeight, "T_i, eta_i / (2 eta0), gamma");
        panel.plot.series.push_back(profile_series(profile(p, "T_heavy"), "T_1 (heavy)", colour(0)));
        panel.plot.series.push_back(profile_series(profile(p, "T_light"), "T_2", colour(1)));
        const double scale = 1 / (2 * p.eta0);
        panel.plot.series.push_back(
            profile_series(scaled(profile(p, "eta_heavy"), scale), "eta_1 / (2 eta0)", colour(2)));
        panel.plot.series.push_back(
            profile_series(scaled(profile(p, "eta_light"), scale), "eta_2 / (2 eta0)", colour(4)));
        panel.plot.series.push_back(profile_series(profile(p, "gamma"), "gamma = T_2 / T_1", kBlack));
        panel.plot.series.back().dashed = true;
        if (k == 0) {
            panel.plot.series.push_back(
                profile_series(profile(x8, "gamma"), "gamma, eta_1,0 = 8 eta_2,0", colour(3)));
            panel.plot.series.back().line = false;
        }
        f.figure.panels.push_back(std::move(panel));
        gamma_claims(p, label, out);
        const MeanError h1 = heterogeneity(profile(p, "rho_heavy")),
                        h2 = heterogeneity(profile(p, "rho_light"));
        out.claims.push_back(
            stated(check_monotonic({h2.mean, h1.mean}, {h2.error, h1.error}, true, 2, {"light", "heavy"}),
                   "the heavier particles have the more heterogeneous density profile (" + label + ")"));
        const auto [gv, gerr] = mid(p, "gamma");
        g.push_back(gv);
        ge.push_back(gerr);
    }
    out.plots.push_back(std::move(f));
    out.claims.push_back(stated(check_monotonic(g, ge, false, 2, {"m1 = 3 m2", "m1 = 5 m2"}),
                                "gamma decreases as the mass ratio increases (mid-cell gamma)"));
    gamma_claims(x8, "m1 = 3 m2, eta_1,0 = 8 eta_2,0", out);
    return out;
}

// ---- Fig. 14 -----------------------------------------------------------------------------------

ItemOutput build_fig14(const Inputs& in) {
    const StudyData& s = study(in, "fig14");
    ItemOutput out;
    PlotFile f;
    f.name = "fig14";
    f.figure.title =
        "Fig. 14: alpha_ij = 0.7;0.8;0.9 (lines) and 0.9;0.8;0.7 (symbols); m1 = 3 m2, eta0 = 0.015";
    render::FigurePanel a, b;
    a.plot = plot("(a) densities", kHeight, "rho_i");
    b.plot = plot("(b) temperature ratio", kHeight, "gamma = T_2 / T_1");
    std::vector<double> g, ge;
    const char* names[] = {"0.7;0.8;0.9", "0.9;0.8;0.7"};
    for (std::size_t k = 0; k < s.points.size() && k < 2; ++k) {
        const PointData& p = s.points[k];
        const bool lines = k == 0;
        a.plot.series.push_back(
            profile_series(profile(p, "rho_heavy"), std::string("rho_1, ") + names[k], colour(0), !lines));
        a.plot.series.push_back(
            profile_series(profile(p, "rho_light"), std::string("rho_2, ") + names[k], colour(1), !lines));
        b.plot.series.push_back(
            profile_series(profile(p, "gamma"), std::string("gamma, ") + names[k], colour(2 + k), !lines));
        if (!lines) {
            for (std::size_t j = a.plot.series.size() - 2; j < a.plot.series.size(); ++j)
                a.plot.series[j].line = false;
            b.plot.series.back().line = false;
        }
        gamma_claims(p, names[k], out);
        const auto [gv, gerr] = mid(p, "gamma");
        g.push_back(gv);
        ge.push_back(gerr);
    }
    f.figure.panels.push_back(std::move(a));
    f.figure.panels.push_back(std::move(b));
    out.plots.push_back(std::move(f));
    out.claims.push_back(
        stated(check_monotonic(g, ge, false, 2, {"0.7;0.8;0.9", "0.9;0.8;0.7"}),
               "gamma is smaller for alpha_ij = 0.9;0.8;0.7 than for 0.7;0.8;0.9 (mid-cell)"));
    return out;
}

// ---- Fig. 15 -----------------------------------------------------------------------------------

ItemOutput build_fig15(const Inputs& in) {
    const StudyData& s = study(in, "fig15");
    ItemOutput out;
    PlotFile f;
    f.name = "fig15";
    f.figure.title = "Fig. 15: m1 = 3 m2, alpha_ij = 0.9;0.8;0.7, N = 500, alpha_t = 0, vibrating walls";
    render::FigurePanel a, b;
    a.plot = plot("(a) T_2 / T_1", kHeight, "gamma");
    b.plot = plot("(b) T_2x / T_1x", kHeight, "gamma_x");
    for (std::size_t k = 0; k < s.points.size(); ++k) {
        const PointData& p = s.points[k];
        const std::string label = "eta0 " + point_value(p, "eta0");
        a.plot.series.push_back(profile_series(profile(p, "gamma"), label, colour(k)));
        b.plot.series.push_back(profile_series(profile(p, "gamma_x"), label, colour(k)));
        const auto [gx, gxe] = mid(p, "gamma_x");
        const auto [g, ge] = mid(p, "gamma");
        const auto [gy, gye] = mid(p, "gamma_y");
        out.claims.push_back(
            stated(check_monotonic({gx, g, gy}, {gxe, ge, gye}, false, 2, {"gamma_x", "gamma", "gamma_y"}),
                   "gamma_x > gamma > gamma_y (mid-cell, " + label + ")"));
        out.claims.push_back(
            stated(check_walls_vs_middle(profile(p, "gamma_x"), 0.1, 0.4, 0.6, 3, +1, "gamma_x"),
                   "gamma_x decreases from the walls to the centre (" + label + ")"));
        out.claims.push_back(stated(check_walls_vs_middle(profile(p, "gamma"), 0.1, 0.4, 0.6, 3, -1, "gamma"),
                                    "gamma increases from the walls to the centre (" + label + ")"));
        out.claims.push_back(
            stated(check_walls_vs_middle(profile(p, "gamma_y"), 0.1, 0.4, 0.6, 3, -1, "gamma_y"),
                   "gamma_y increases from the walls to the centre (" + label + ")"));
    }
    f.figure.panels.push_back(std::move(a));
    f.figure.panels.push_back(std::move(b));
    out.plots.push_back(std::move(f));
    out.notes = "The experimental insets are not drawn (no data here).";
    return out;
}

// ---- Fig. 16 -----------------------------------------------------------------------------------

ItemOutput build_fig16(const Inputs& in) {
    ItemOutput out;
    PlotFile f;
    f.name = "fig16";
    f.figure.title = "Fig. 16: mid-cell gamma against the number fraction x1 = N1/N of heavy disks, N = 500";
    render::FigurePanel a;
    a.plot = plot("", "x1 = N1 / N", "gamma = T_2 / T_1");
    const struct {
        const char* name;
        const char* label;
        bool increasing;
    } sets[] = {{"fig16", "alpha_ij 0.9;0.8;0.7 (heavy more elastic)", true},
                {"fig16-reverse", "alpha_ij 0.7;0.8;0.9 (heavy less elastic)", false}};
    for (std::size_t k = 0; k < 2; ++k) {
        const StudyData& s = study(in, sets[k].name);
        render::Series ser;
        ser.label = sets[k].label;
        ser.colour = colour(k);
        ser.markers = true;
        std::vector<std::string> names;
        for (const PointData& p : s.points) {
            const auto [g, ge] = mid(p, "gamma");
            ser.x.push_back(std::stod(point_value(p, "species[0].fraction")));
            ser.y.push_back(g);
            ser.y_err.push_back(ge);
            names.push_back("x1 " + point_value(p, "species[0].fraction"));
        }
        // Increasing: at every step; the "relatively weak decrease": from the lowest x1 to the highest.
        std::vector<double> v = ser.y, e = ser.y_err;
        if (!sets[k].increasing && v.size() > 2) {
            v = {v.front(), v.back()};
            e = {e.front(), e.back()};
            names = {names.front(), names.back()};
        }
        out.claims.push_back(stated(
            check_monotonic(v, e, sets[k].increasing, 2, names),
            std::string("as x1 rises gamma ") + (sets[k].increasing ? "increases" : "decreases") +
                " when the heavy particles are the " + (sets[k].increasing ? "more" : "less") + " elastic"));
        a.plot.series.push_back(std::move(ser));
    }
    f.figure.panels.push_back(std::move(a));
    out.plots.push_back(std::move(f));
    out.notes =
        "The caption gives no mixture and no fractions: m1 = 3 m2, eta0 = 0.015, alpha_t = 0 and x1 = 0.2, "
        "0.5, "
        "0.888 (N1/N2 = 1/4, 1, 7.9) were chosen. The paper calls the decrease for heavy less elastic grains "
        "'relatively weak'; the check asks for a decrease beyond 2 combined errors from x1 = 0.2 to 0.888.";
    return out;
}

// ---- Fig. 17 -----------------------------------------------------------------------------------

ItemOutput build_fig17(const Inputs& in) {
    const PointData& vib = only(in, "fig17");
    const PointData& hom = only(in, "fig17-homogeneous");
    ItemOutput out;
    PlotFile f;
    f.name = "fig17";
    f.figure.title =
        "Fig. 17: P_i(c_x), c_i,x = v_i,x / sqrt(T_i,x); eta0 = 0.015, N = 500, 0.9;0.8;0.7, m1 = 3 m2, "
        "alpha_t = 0";
    const struct {
        const PointData* p;
        const char* title;
        const char* label;
    } cases[] = {
        {&vib, "(a) vibrating walls (bulk 0.2-0.8 L)", "vibrating walls"},
        {&hom, "(b) homogeneous white-noise driving (not in the paper's figure)", "homogeneous driving"}};
    for (const auto& c : cases) {
        render::FigurePanel panel;
        panel.plot = plot(c.title, "c_x", "P_i(c_x)", AxisScale::Linear, AxisScale::Log);
        panel.plot.y.min = 1e-5;
        const ResultTable& t = need(*c.p, "distributions/cx.csv");
        panel.plot.series.push_back(column_series(t, "P_heavy", "P_1 (heavy)", colour(0)));
        panel.plot.series.back().line = false;
        panel.plot.series.push_back(column_series(t, "P_light", "P_2 (light)", colour(1)));
        panel.plot.series.back().line = false;
        panel.plot.series.push_back(column_series(t, "gaussian", "unit Gaussian", kBlack));
        panel.plot.series.back().markers = false;
        panel.plot.series.back().y_err.clear();
        panel.plot.series.back().reference = true;
        f.figure.panels.push_back(std::move(panel));
        const obs::Column* p1 = column(t, "P_heavy");
        const obs::Column* p2 = column(t, "P_light");
        const obs::Column* g = column(t, "gaussian");
        if (!p1 || !p2 || !g) throw std::runtime_error("cx.csv lacks P_heavy, P_light or gaussian");
        // P_1 - P_2 over |c_x| <= 3 beyond the error bars, against the height of the peak.
        std::vector<double> diff, err;
        double peak = 0;
        for (std::size_t i = 0; i < t.x.size(); ++i) {
            peak = std::max(peak, p1->value[i]);
            if (std::fabs(t.x[i]) > 3) continue;
            diff.push_back(p1->value[i] - p2->value[i]);
            err.push_back(std::hypot(p1->error[i], p2->error[i]));
        }
        Claim cl =
            check_between(excess_rms(diff, err) / peak, 0, 0.02,
                          "rms of P_1 - P_2 beyond the error bars over |c_x| <= 3, over the peak of P_1");
        out.claims.push_back(stated(cl, std::string("P_1(c_x) ~ P_2(c_x) (") + c.label + ")"));
    }
    out.plots.push_back(std::move(f));
    const auto [gv, gve] = mid(vib, "gamma");
    const auto [gh, ghe] = mid(hom, "gamma");
    out.claims.push_back(
        stated(check_monotonic({gh, gv}, {ghe, gve}, true, 3, {"homogeneous", "vibrating walls"}),
               "homogeneous driving and vibrating walls give different gamma (the stochastic "
               "thermostat's is smaller here)"));
    out.notes =
        "The homogeneous case is the preset homogeneous_mixture (white noise with equal velocity kicks for "
        "both "
        "species, ref. [17]'s thermostat, periodic box); its gamma is the whole box's. The paper says only "
        "that "
        "the injection mechanism changes gamma; which way is what this program finds.";
    return out;
}

}  // namespace

void add_mixture_items(std::vector<Item>& items) {
    items.push_back(
        {"fig11",
         "Fig. 11: equation of state (11) of the mixture",
         "(a) Symbols: the pressure from the complete equation of state (11) with Enskog correction; lines: "
         "the ideal part rho_1 T_1 + rho_2 T_2. Upper set eta0 = 0.015, alpha_ij = 0.9;0.8;0.7, m1 = 5 m2; "
         "middle eta0 = 0.04, 0.9;0.8;0.7, m1 = 3 m2; lower eta0 = 0.04, 0.7;0.8;0.9, m1 = 3 m2. (b) The "
         "same with the vertical temperatures T_i,y: the yy component of the pressure tensor.",
         {single("fig11-upper", "fig11_mixture_pressure", {"box.eta0=0.015", "species[0].mass=5.0"}),
          single("fig11-middle", "fig11_mixture_pressure", {}),
          single("fig11-lower", "fig11_mixture_pressure", {kReverse})},
         build_fig11});
    items.push_back(
        {"fig12",
         "Fig. 12: temperature profiles of a mixture fitted with eq. (8)",
         "Temperature profiles for an equimolar granular mixture, driven by vibrating walls. Symbols: MD; "
         "lines: fits to the analytical expression of the single-component case. Particle 1 (the heaviest) "
         "has m1 = 3 m2; its temperature T_1 corresponds to the two lower sets.",
         {single("fig12", "fig12_mixture_temperature_fit", {})},
         build_fig12});
    items.push_back(
        {"fig13",
         "Fig. 13: profiles of a mixture, m1 = 3 m2 and 5 m2",
         "(a) m1 = 3 m2, eta0 = 0.015, alpha_ij = 0.85, N = 500, eta_1,0 = eta_2,0: temperature profiles of "
         "both species, eta_2/(2 eta0) and eta_1/(2 eta0); the dashed curve gamma = T_2/T_1, the circles "
         "gamma for eta_1,0 = 8 eta_2,0. (b) The same with m1 = 5 m2.",
         {study_of("fig13", "fig13_mass_ratio", {"species[0].mass=3.0,5.0"}),
          single("fig13-x8", "fig13_mass_ratio", {"species[0].fraction=0.888", "species[1].fraction=0.112"})},
         build_fig13});
    items.push_back(
        {"fig14",
         "Fig. 14: reversed inelasticities",
         "Density profiles and temperature ratio profiles. Lines: alpha_ij = 0.7;0.8;0.9; symbols: the "
         "'reverse' 0.9;0.8;0.7. alpha_t = 0, m1 = 3 m2, eta_1,0 = eta_2,0, eta0 = 0.015. The density of "
         "heavy particles is more peaked and denser in the middle.",
         {study_of("fig14", "fig14_reverse_inelasticities",
                   {"restitution.alpha=[[0.7,0.8],[0.8,0.9]],[[0.9,0.8],[0.8,0.7]]"})},
         build_fig14});
    items.push_back(
        {"fig15",
         "Fig. 15: effect of density on the temperature ratios",
         "Effect of density on the temperature ratio for m1 = 3 m2, alpha_ij = 0.9;0.8;0.7 (vibrating "
         "walls). (a) the total ratio T_2/T_1, (b) the ratio of horizontal temperatures T_2x/T_1x.",
         {study_of("fig15", "fig15_mixture_density", {"eta0=0.015,0.04"})},
         build_fig15});
    Study f16 = study_of("fig16", "fig16_number_fraction",
                         {"species[0].fraction=0.2,0.5,0.888", "species[1].fraction=0.8,0.5,0.112"});
    f16.zip = true;
    Study f16r = f16;
    f16r.name = "fig16-reverse";
    f16r.sets = {kReverse};
    items.push_back(
        {"fig16",
         "Fig. 16: influence of the number fraction on gamma",
         "Influence of number fraction on the temperature ratio T_2/T_1. N = N1 + N2 = 500 (vibrating "
         "walls); N1/N2 = 8 corresponds to eta_1,0 = 8 eta_2,0.",
         {f16, f16r},
         build_fig16});
    items.push_back(
        {"fig17",
         "Fig. 17: velocity distributions of the two species",
         "PDFs of the rescaled horizontal velocities c_i,x = v_i,x / sqrt(T_i,x) for an equimolar mixture: "
         "P_1 (heavy) and P_2 (light). eta0 = 0.015, N = 500, alpha_ij = 0.9,0.8,0.7, m1 = 3 m2, alpha_t = "
         "0. The solid line is the Gaussian with variance 1.",
         {single("fig17", "table2_mixture", {}), single("fig17-homogeneous", "homogeneous_mixture", {})},
         build_fig17});
}

}  // namespace vg::app::reproduce
