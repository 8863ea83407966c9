// The distributions of section III (Figs. 6, 7, 9, 10): P(c_y) by height, P(c_x) and the angular
// velocities, mu(alpha_1d | g_x), rho(beta).
#include <cmath>
#include <tuple>

#include "app/reproduce/plot_helpers.hpp"
#include "app/reproduce/registry.hpp"

namespace vg::app::reproduce {
namespace {

using render::AxisScale;

// ---- Fig. 6 ------------------------------------------------------------------------------------

// The cy slices of the folded cell (10 of L/2): nearest the wall first.
const char* const kCySlices[] = {"P_all_y0.000-0.050", "P_all_y0.100-0.150", "P_all_y0.200-0.250",
                                 "P_all_y0.450-0.500"};
const char* const kCyLabels[] = {"y' < 0.05 L", "0.10-0.15 L", "0.20-0.25 L", "0.45-0.50 L (middle)"};

ItemOutput build_fig6(const Inputs& in) {
    const PointData& saw = study(in, "fig6").points.at(0);
    const PointData& thermal = study(in, "fig6-thermal").points.at(0);
    ItemOutput out;
    PlotFile f;
    f.name = "fig06";
    f.figure.title =
        "Fig. 6: P(c_y) by height y' from the nearer wall (c_y > 0 away from it); eta0 0.04, N 500, "
        "alpha 0.9, alpha_t 0";
    const struct {
        const PointData* p;
        const char* title;
    } walls[] = {{&saw, "(a) vibrating (sawtooth) walls"}, {&thermal, "(b) thermal walls"}};
    for (const auto& w : walls) {
        render::FigurePanel panel;
        panel.plot = plot(w.title, "c_y = v_y / sqrt(T_y)", "P(c_y)");
        panel.plot.x.min = -4;
        panel.plot.x.max = 4;
        const ResultTable& t = need(*w.p, "distributions/cy_slices.csv");
        for (std::size_t k = 0; k < 4; ++k) {
            render::Series s = clip_x(column_series(t, kCySlices[k], kCyLabels[k], colour(k)), -4, 4);
            s.markers = false;
            panel.plot.series.push_back(std::move(s));
        }
        panel.plot.series.push_back(clip_x(column_series(t, "gaussian", "unit Gaussian", kGrey), -4, 4));
        panel.plot.series.back().markers = false;
        panel.plot.series.back().dashed = true;
        panel.plot.series.back().y_err.clear();
        panel.plot.series.back().reference = true;
        f.figure.panels.push_back(std::move(panel));
    }
    out.plots.push_back(std::move(f));
    auto dip = [&](const PointData& p) {
        const ResultTable& t = need(p, "distributions/cy_slices.csv");
        const obs::Column* c = column(t, kCySlices[0]);
        return c ? dip_ratio(t.x, c->value, 1.0) : NAN;
    };
    out.claims.push_back(
        stated(check_between(dip(saw), 0, 0.8,
                             "dip between the two highest peaks of P(c_y) at y' < 0.05 L over "
                             "the lower peak (1 = one peak)"),
               "next to a vibrating wall P(c_y) has two separate peaks (incoming and outgoing)"));
    out.claims.push_back(
        stated(check_between(dip(thermal), 0.8, 1.0,
                             "dip between the two highest peaks of P(c_y) at y' < 0.05 L over the "
                             "lower peak (1 = one peak)"),
               "next to a thermal wall P(c_y) is smooth (no separate peaks)"));
    out.notes =
        "Peaks are local maxima of the histogram after a 3-bin moving average, at least 1 apart in c_y; "
        "'two peaks' means a dip below 0.8 of the lower one. The thermal walls are at T0 = 1.";
    return out;
}

// ---- Fig. 7 ------------------------------------------------------------------------------------

ItemOutput build_fig7(const Inputs& in) {
    const StudyData& s = study(in, "fig7");
    ItemOutput out;
    PlotFile f;
    f.name = "fig07";
    f.figure.title = "Fig. 7: eta0 = 0.015, N = 500, alpha_t = 0, sawtooth walls; bulk 0.2-0.8 L";
    render::FigurePanel a, b;
    a.weight = 1.3f;
    a.plot =
        plot("(a) P(c_x), linear-log", "c_x = v_x / sqrt(T_x)", "P(c_x)", AxisScale::Linear, AxisScale::Log);
    b.plot = plot("(b) angular velocities", "c_w = w / sqrt(T_r / I)", "P(c_w)", AxisScale::Linear,
                  AxisScale::Log);
    a.plot.y.min = 1e-5;
    b.plot.y.min = 1e-5;
    std::vector<double> tails, tail_errs;
    std::vector<std::string> names;
    for (std::size_t k = 0; k < s.points.size(); ++k) {
        const PointData& p = s.points[k];
        const std::string label = "alpha " + point_value(p, "alpha");
        const ResultTable& cx = need(p, "distributions/cx.csv");
        const ResultTable& om = need(p, "distributions/omega.csv");
        a.plot.series.push_back(column_series(cx, "P_all", label, colour(k)));
        a.plot.series.back().line = false;
        b.plot.series.push_back(column_series(om, "P_all", label, colour(k)));
        b.plot.series.back().line = false;
        const obs::Column* P = column(cx, "P_all");
        const obs::Column* G = column(cx, "gaussian");
        if (P == nullptr || G == nullptr) throw std::runtime_error("cx.csv lacks P_all or gaussian");
        const MeanError centre = band_sum(cx.x, P->value, P->error, 0, 0.25);
        const MeanError g_centre = band_sum(cx.x, G->value, {}, 0, 0.25);
        const MeanError tail = band_sum(cx.x, P->value, P->error, 2.5, 10);
        const MeanError g_tail = band_sum(cx.x, G->value, {}, 2.5, 10);
        out.claims.push_back(stated(
            check_monotonic({g_centre.mean, centre.mean}, {0.0, centre.error}, true, 2, {"Gaussian", "MD"}),
            "small velocities are overpopulated against the Gaussian (P(c_x) summed over "
            "|c_x| < 0.25, " +
                label + ")"));
        out.claims.push_back(
            stated(check_monotonic({g_tail.mean, tail.mean}, {0.0, tail.error}, true, 2, {"Gaussian", "MD"}),
                   "high velocities are overpopulated against the Gaussian (P(c_x) summed over "
                   "|c_x| > 2.5, " +
                       label + ")"));
        tails.push_back(tail.mean);
        tail_errs.push_back(tail.error);
        names.push_back(label);
        // The same at every height outside the boundary layers: the Sonine a2 of the slices.
        if (const ResultTable* sl = table(p, "distributions/cx_slices.csv")) {
            std::vector<double> a2, none;
            std::vector<std::string> which;
            for (const char* slice :
                 {"P_all_y0.100-0.200", "P_all_y0.200-0.300", "P_all_y0.300-0.400", "P_all_y0.400-0.500"}) {
                a2.push_back(table_stat(*sl, std::string(slice) + ".a2"));
                none.push_back(0.0);
                which.push_back(std::string(slice).substr(7));
            }
            if (k == 0)
                out.claims.push_back(stated(check_all_close(a2, none, 0.05, 0, which),
                                            "at low density P(c_x) is the same at every height outside the "
                                            "boundary layers (Sonine a2 of the slices y' = 0.1-0.5 L, " +
                                                label + ")"));
        }
    }
    // Points: alpha 0.9 then 0.8: broader (more weight in the tails) for the smaller alpha.
    if (tails.size() == 2)
        out.claims.push_back(stated(check_monotonic(tails, tail_errs, true, 2, names),
                                    "P(c_x) broadens as alpha decreases (weight at |c_x| > 2.5)"));
    a.plot.series.push_back(
        column_series(need(s.points[0], "distributions/cx.csv"), "gaussian", "unit Gaussian", kBlack));
    a.plot.series.back().markers = false;
    a.plot.series.back().y_err.clear();
    a.plot.series.back().reference = true;
    f.figure.panels.push_back(std::move(a));
    f.figure.panels.push_back(std::move(b));
    out.plots.push_back(std::move(f));
    out.notes =
        "The experimental data (circles in the paper) are not available here and are not drawn. 'The same "
        "at every height' is Sonine a2 of the folded slices 0.1-0.5 L within 0.05 of each other.";
    return out;
}

// ---- Fig. 9 ------------------------------------------------------------------------------------

struct ShapeFits {
    LogLinearFit gauss, expo;  // ln mu against (alpha_1d g_x)^2 and against alpha_1d g_x
};

// The large-alpha_1d side of mu(alpha_1d | g_x) (alpha_1d g_x from 1.2 g_x on) in both forms.
ShapeFits shape_fits(const ResultTable& t, const std::string& col, double gx) {
    const obs::Column* c = column(t, col);
    if (c == nullptr) throw std::runtime_error("alpha1d_given_gx.csv lacks " + col);
    std::vector<double> ag, ag2;
    for (double a : t.x) {
        ag.push_back(a * gx);
        ag2.push_back(a > 0 ? a * a * gx * gx : -1.0);  // the positive side only
    }
    const double lo = 1.2 * gx;
    return {fit_log_linear(ag2, c->value, c->error, lo * lo, 1e9, 0.3),
            fit_log_linear(ag, c->value, c->error, lo, 1e9, 0.3)};
}

ItemOutput build_fig9(const Inputs& in) {
    const PointData& vib = study(in, "fig9").points.at(0);
    const PointData& thermal = study(in, "fig9-thermal").points.at(0);
    const PointData& soft = study(in, "fig9-alpha0.8").points.at(0);
    ItemOutput out;
    PlotFile f;
    f.name = "fig09";
    f.figure.title =
        "Fig. 9: mu(alpha_1d | g_x), g = v_12 / sqrt(2T); alpha = 0.9, alpha_t = 0, eta0 = 0.015, N = 500";
    render::FigurePanel a, b;
    a.plot = plot("(a) g_x = 1: vibrating and thermal walls", "alpha_1d", "mu(alpha_1d | g_x = 1)",
                  AxisScale::Linear, AxisScale::Log);
    a.plot.x.min = -2;
    a.plot.x.max = 6;
    a.plot.y.min = 1e-4;
    const ResultTable& tv = need(vib, "distributions/alpha1d_given_gx.csv");
    const ResultTable& tt = need(thermal, "distributions/alpha1d_given_gx.csv");
    for (const auto& [t, label, k] :
         {std::tuple{&tv, "vibrating walls", 0}, std::tuple{&tt, "thermal walls (T0 = 1)", 1}}) {
        render::Series ser =
            clip_x(column_series(*t, "mu_gx1", label, colour(static_cast<std::size_t>(k))), -2, 6);
        ser.line = false;
        a.plot.series.push_back(std::move(ser));
    }
    b.plot = plot("(b) vibrating walls, against (alpha_1d g_x)^2 (alpha_1d > 0)", "(alpha_1d g_x)^2",
                  "mu(alpha_1d | g_x)", AxisScale::Linear, AxisScale::Log);
    b.plot.x.min = 0;
    b.plot.x.max = 25;
    b.plot.y.min = 1e-4;
    const char* gxs[] = {"0.2", "0.5", "1", "1.5", "2", "3", "4", "5"};
    for (std::size_t k = 0; k < 8; ++k) {
        const obs::Column* c = column(tv, std::string("mu_gx") + gxs[k]);
        if (c == nullptr) continue;
        const double gx = std::stod(gxs[k]);
        render::Series ser;
        ser.label = std::string("g_x = ") + gxs[k];
        ser.colour = colour(k);
        ser.markers = true;
        ser.line = false;
        for (std::size_t i = 0; i < tv.x.size(); ++i) {
            if (tv.x[i] <= 0 || !(c->value[i] > 0)) continue;
            const double x = std::pow(tv.x[i] * gx, 2);
            if (x > 25) continue;
            ser.x.push_back(x);
            ser.y.push_back(c->value[i]);
            ser.y_err.push_back(c->error[i]);
        }
        b.plot.series.push_back(std::move(ser));
    }
    f.figure.panels.push_back(std::move(a));
    f.figure.panels.push_back(std::move(b));
    out.plots.push_back(std::move(f));

    const ShapeFits v = shape_fits(tv, "mu_gx1", 1.0), th = shape_fits(tt, "mu_gx1", 1.0);
    auto shape_claim = [](const ShapeFits& s, bool gaussian, const std::string& statement) {
        Claim c;
        c.statement = statement;
        c.quantity =
            "weighted rms of ln mu about a straight line against (alpha_1d g_x)^2 and against alpha_1d g_x, "
            "g_x = 1, alpha_1d >= 1.2 (bins with a relative error below 0.3)";
        c.threshold = gaussian ? "rms against (alpha_1d g_x)^2 smaller" : "rms against alpha_1d g_x smaller";
        c.measured = "against (a g)^2: " + num(s.gauss.rms) + " (" + std::to_string(s.gauss.points) +
                     " bins), against a g: " + num(s.expo.rms) + " (" + std::to_string(s.expo.points) +
                     " bins)";
        c.passed = s.gauss.points >= 3 && s.expo.points >= 3 &&
                   (gaussian ? s.gauss.rms < s.expo.rms : s.expo.rms < s.gauss.rms);
        return c;
    };
    out.claims.push_back(
        shape_claim(v, true, "vibrating walls: mu(alpha_1d | g_x) decays like exp(-(alpha_1d g_x)^2 / R)"));
    out.claims.push_back(
        shape_claim(th, false, "thermal walls: mu(alpha_1d | g_x) decays like exp(-alpha_1d g_x / R')"));
    const ShapeFits s8 = shape_fits(need(soft, "distributions/alpha1d_given_gx.csv"), "mu_gx1", 1.0);
    const double r9 = -1 / v.gauss.slope, r8 = -1 / s8.gauss.slope;
    Claim r = check_monotonic({r9, r8}, {0.0, 0.0}, true, 0, {"R(alpha 0.9)", "R(alpha 0.8)"});
    r.quantity = "R = -1 / slope of ln mu(alpha_1d | g_x = 1) against (alpha_1d g_x)^2, alpha_1d >= 1.2; " +
                 r.quantity;
    r.threshold = "R(0.8) > R(0.9) (point estimates)";
    out.claims.push_back(stated(r, "the cutoff R increases as alpha decreases"));
    out.notes =
        "g_x is the component of g = v_12 / sqrt(2 T(y)) with the local total temperature; a collision "
        "counts in "
        "the g_x window when |g_x| is within 10% of the value (observables.gx_halfwidth). The thermal walls "
        "are at "
        "T0 = 1. Which form fits better is decided on the same bins by the rms of ln mu about each straight "
        "line.";
    return out;
}

// ---- Fig. 10 -----------------------------------------------------------------------------------

ItemOutput build_fig10(const Inputs& in) {
    const StudyData& s = study(in, "fig10");
    ItemOutput out;
    PlotFile f;
    f.name = "fig10";
    f.figure.title = "Fig. 10: rho(beta), beta = |v'_12| / |v_12| (eq. 10), alpha = 0.9, eta0 = 0.015";
    render::FigurePanel a;
    a.plot = plot("", "beta", "rho(beta)");
    a.plot.x.min = 0;
    a.plot.x.max = 1.6;
    std::vector<double> widths, errs;
    std::vector<std::string> names;
    for (std::size_t k = 0; k < s.points.size(); ++k) {
        const PointData& p = s.points[k];
        const std::string label = "alpha_t " + point_value(p, "restitution.alpha_t");
        const ResultTable& t = need(p, "distributions/beta.csv");
        render::Series ser = clip_x(column_series(t, "rho", label, colour(k)), 0, 1.6);
        ser.markers = false;
        a.plot.series.push_back(ser);
        const obs::Column* r = column(t, "rho");
        const MeanError ms = histogram_mean_std(t.x, r->value);
        // The standard deviation's standard error ~ sd / sqrt(2 n), n the collisions counted.
        const double n = summary_value(p, "/alpha1d/collisions").first;
        widths.push_back(ms.error);
        errs.push_back(n > 0 ? ms.error / std::sqrt(2 * n) * 3 : NAN);  // x3: collisions are correlated
        names.push_back(label);
    }
    f.figure.panels.push_back(std::move(a));
    out.plots.push_back(std::move(f));
    out.claims.push_back(stated(check_monotonic(widths, errs, true, 2, names),
                                "rho(beta) becomes wider as alpha_t increases (standard deviation of beta)"));
    out.notes =
        "Smooth disks (alpha_t = -1) have beta <= 1 only: they are drawn as the reference. The caption's "
        "alpha_t values are not given: -1, -0.5, 0 and 0.5 were chosen. The error of each width is 3 sd / "
        "sqrt(2 n) over n collisions (the factor 3 for the correlations between collisions).";
    return out;
}

}  // namespace

void add_distribution_items(std::vector<Item>& items) {
    Study thermal = study_of("fig6-thermal", "fig06_vertical_velocity", {});
    thermal.sets = {"walls.kind=thermal"};
    items.push_back(
        {"fig6",
         "Fig. 6: P(c_y) at several heights, vibrating and thermal walls",
         "Probability distribution function of the vertical velocity component c_y = v_y / sqrt(T_y) "
         "for different heights; <c_y^2> = 1 whatever y. eta0 = 0.04, N = 500, alpha = 0.9, alpha' = 0. "
         "(Text: a smooth distribution near a thermal wall, two separated peaks for vibrating walls.)",
         {study_of("fig6", "fig06_vertical_velocity", {}), thermal},
         build_fig6});
    items.push_back(
        {"fig7",
         "Fig. 7: P(c_x) and the angular-velocity distribution",
         "(a) PDF of c_x = v_x / sqrt(T_x) on a linear-log plot; eta0 = 0.015, N = 500, alpha = 0.9, 0.8, "
         "alpha' = 0. The solid line is the unit Gaussian. (b) PDF of the angular velocities for the "
         "same parameters.",
         {study_of("fig7", "fig07_horizontal_velocity", {"alpha=0.9,0.8"})},
         build_fig7});
    Study f9t = study_of("fig9-thermal", "fig09_conditional_alpha1d", {});
    f9t.sets = {"walls.kind=thermal"};
    items.push_back({"fig9",
                     "Fig. 9: the conditional distribution mu(alpha_1d | g_x)",
                     "(a) Conditional PDF of alpha_1d for a given value g_x of order unity. Note the "
                     "different shapes for "
                     "thermal and vibrating walls. (b) Same, as a function of (alpha_1d g_x)^2 (g_x = 0.2, "
                     "0.5, 1, 1.5, 2, "
                     "3, 4, 5) for vibrated walls with alpha = 0.9, alpha' = 0 and eta0 = 0.015.",
                     {study_of("fig9", "fig09_conditional_alpha1d", {}), f9t,
                      study_of("fig9-alpha0.8", "fig09_conditional_alpha1d", {"alpha=0.8"})},
                     build_fig9});
    items.push_back(
        {"fig10",
         "Fig. 10: the energy restitution coefficient beta",
         "Probability distribution function of energy restitution coefficients beta. Various tangential "
         "restitution coefficients alpha' are considered for alpha = 0.9 and eta0 = 1.5%.",
         {study_of("fig10", "fig10_beta", {"restitution.alpha_t=-1.0,-0.5,0.0,0.5"})},
         build_fig10});
}

}  // namespace vg::app::reproduce
