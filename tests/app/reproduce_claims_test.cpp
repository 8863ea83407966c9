// The claim checks of `vibrogas reproduce` (app/reproduce/claims.hpp), each on synthetic data that
// passes it and on data that fails it: a check that cannot fail would pass any program.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "app/reproduce/claims.hpp"
#include "app/reproduce/figure_files.hpp"
#include "app/reproduce/tables.hpp"

namespace vg::app::reproduce {
namespace {

// 50 slices of a unit-height cell with f(y) and a constant error.
Profile synthetic(const std::function<double(double)>& f, double error = 0.01) {
    Profile p;
    for (int i = 0; i < 50; ++i) {
        const double y = (i + 0.5) / 50;
        p.y.push_back(y);
        p.value.push_back(f(y));
        p.error.push_back(error);
    }
    return p;
}

// The anisotropy of Fig. 3: high at the walls, decaying into a flat middle.
double fig3_like(double y) {
    const double d = std::min(y, 1 - y);
    return 0.05 + 0.35 * std::exp(-d / 0.06);
}

TEST(ReproduceClaims, AboveHoldsForTyOverTxAndFailsWhenTheyCrossAnywhere) {
    const Profile ty = synthetic([](double y) { return 1.2 + std::pow(y - 0.5, 2); });
    const Profile tx = synthetic([](double y) { return 1.0 + std::pow(y - 0.5, 2); });
    EXPECT_TRUE(check_above(ty, tx, 0, 1, 2, "Ty", "Tx").passed);
    Profile crossing = ty;
    crossing.value[10] = 0.5;  // one height where T_y < T_x by many sigma
    EXPECT_FALSE(check_above(crossing, tx, 0, 1, 2, "Ty", "Tx").passed);
    EXPECT_FALSE(check_above(tx, tx, 0, 1, 2, "Tx", "Tx").passed) << "a tie is not an order";
}

TEST(ReproduceClaims, NaNSlicesAreLeftOutNotCountedAsFailures) {
    Profile ty = synthetic([](double) { return 2.0; }), tx = synthetic([](double) { return 1.0; });
    ty.value[0] = NAN;  // a slice no disk centre visited
    EXPECT_TRUE(check_above(ty, tx, 0, 1, 2, "Ty", "Tx").passed);
}

TEST(ReproduceClaims, WallsVsMiddleSeesTheAnisotropyPeakAndNotAFlatProfile) {
    EXPECT_TRUE(check_walls_vs_middle(synthetic(fig3_like), 0.1, 0.4, 0.6, 3, +1, "A").passed);
    EXPECT_FALSE(
        check_walls_vs_middle(synthetic([](double) { return 0.1; }), 0.1, 0.4, 0.6, 3, +1, "A").passed);
    // Density is lower at the walls: sign -1 passes for a dip, fails for the peak.
    EXPECT_TRUE(check_walls_vs_middle(synthetic([](double y) { return 1 - fig3_like(y); }), 0.1, 0.4, 0.6, 3,
                                      -1, "rho")
                    .passed);
    EXPECT_FALSE(check_walls_vs_middle(synthetic(fig3_like), 0.1, 0.4, 0.6, 3, -1, "A").passed);
}

TEST(ReproduceClaims, PlateauPassesAFlatMiddleAndFailsAParabola) {
    EXPECT_TRUE(check_plateau(synthetic(fig3_like), 0.3, 0.1, 0.1, "A").passed);
    // A parabola still falling in the middle: a straight line through the folded half sees the slope.
    const Profile parabola = synthetic([](double y) { return 0.05 + 1.4 * std::pow(y - 0.5, 2); });
    EXPECT_FALSE(check_plateau(parabola, 0.3, 0.1, 0.1, "A").passed);
    EXPECT_FALSE(check_plateau(synthetic([](double) { return 0.1; }), 0.3, 0.1, 0.1, "A").passed)
        << "no wall-to-middle change: nothing to call a plateau";
}

TEST(ReproduceClaims, FlatAndLessFlatCompareRelativeSpreads) {
    const Profile flat = synthetic([](double) { return 1.0; });
    const Profile bowed = synthetic([](double y) { return 1.0 + 0.5 * std::pow(y - 0.5, 2); });
    EXPECT_TRUE(check_flat(flat, 0.1, 0.9, 0.01, "P").passed);
    EXPECT_FALSE(check_flat(bowed, 0.1, 0.9, 0.01, "P").passed);
    EXPECT_TRUE(check_flat(bowed, 0.1, 0.9, 0.01, "P", false).passed);
    EXPECT_FALSE(check_flat(flat, 0.1, 0.9, 0.01, "P", false).passed);
    // Scatter within the error bars is noise, not a lack of flatness.
    Profile noisy = flat;
    for (std::size_t i = 0; i < noisy.value.size(); ++i) noisy.value[i] += (i % 2 ? 0.01 : -0.01);
    EXPECT_TRUE(check_flat(noisy, 0.1, 0.9, 0.002, "P").passed);
    EXPECT_NEAR(excess_rms({0.03, -0.03}, {0.01, 0.01}), std::sqrt(0.0008), 1e-12);
    EXPECT_TRUE(check_less_flat(bowed, flat, 0.1, 0.9, 1.5, "ideal", "eos").passed);
    EXPECT_FALSE(check_less_flat(flat, bowed, 0.1, 0.9, 1.5, "eos", "ideal").passed);
}

TEST(ReproduceClaims, BetweenNearAllCloseAndMonotonic) {
    EXPECT_TRUE(check_between(0.27, 0.1, 1.0, "fraction").passed);
    EXPECT_FALSE(check_between(0.02, 0.1, 1.0, "fraction").passed);
    EXPECT_FALSE(check_between(NAN, 0.1, 1.0, "fraction").passed);
    EXPECT_TRUE(check_near(-2.04, 0.02, -2.0, 0.1, 2, "p").passed);
    EXPECT_FALSE(check_near(-1.5, 0.02, -2.0, 0.1, 2, "p").passed);
    EXPECT_TRUE(check_all_close({-2.0, -2.05, -1.98}, {0.02, 0.02, 0.02}, 0.1, 2, {"a", "b", "c"}).passed);
    EXPECT_FALSE(check_all_close({-2.0, -2.6}, {0.02, 0.02}, 0.1, 2, {"a", "b"}).passed);
    EXPECT_TRUE(
        check_monotonic({0.88, 0.825, 0.79}, {0.005, 0.005, 0.005}, false, 2, {"a", "b", "c"}).passed);
    EXPECT_FALSE(
        check_monotonic({0.88, 0.875, 0.79}, {0.005, 0.005, 0.005}, false, 2, {"a", "b", "c"}).passed)
        << "a step within its errors is no order";
    EXPECT_FALSE(check_monotonic({0.7, 0.8}, {0.01, 0.01}, false, 2, {"a", "b"}).passed);
}

TEST(ReproduceClaims, PaperValuesAreMatchedWithinStatisticalAndRoundingErrors) {
    EXPECT_EQ(decimals_of("0.825"), 3);
    EXPECT_EQ(decimals_of("1.0"), 1);
    // 0.60 against 0.65: far beyond any error.
    EXPECT_FALSE(compare_with_paper(0.60, 0.002, 3, 0.65, 2, kPaperLevel).passed);
    // With 3 dof the t tails are heavy: 5 combined sigma (0.632 +- 0.002, rounding 0.0029) still passes,
    // with 7 (8 replicas) it does not.
    EXPECT_TRUE(compare_with_paper(0.632, 0.002, 3, 0.65, 2, kPaperLevel).passed);
    EXPECT_FALSE(compare_with_paper(0.632, 0.002, 7, 0.65, 2, kPaperLevel).passed);
    EXPECT_TRUE(compare_with_paper(0.787, 0.004, 3, 0.79, 2, kPaperLevel).passed);
    // The rounding of the printed value counts: 0.8 printed with one decimal is 0.80 +- 0.029.
    EXPECT_TRUE(compare_with_paper(0.82, 0.001, 3, 0.8, 1, kPaperLevel).passed);
    EXPECT_FALSE(compare_with_paper(NAN, 0.001, 3, 0.8, 1, kPaperLevel).passed);
}

TEST(ReproduceClaims, LogLinearFitTellsAGaussianDecayFromAnExponentialOne) {
    // mu ~ exp(-x^2 / R) against x^2 is a line; against x it is not (Fig. 9's two shapes).
    std::vector<double> x, x2, gauss, expo, err_g, err_e;
    for (double a = 1.0; a <= 4.0; a += 0.1) {
        x.push_back(a);
        x2.push_back(a * a);
        gauss.push_back(std::exp(-a * a / 2.0));
        expo.push_back(std::exp(-a / 0.5));
        err_g.push_back(0.01 * gauss.back());
        err_e.push_back(0.01 * expo.back());
    }
    const LogLinearFit g2 = fit_log_linear(x2, gauss, err_g, 0, 100, 0.3),
                       g1 = fit_log_linear(x, gauss, err_g, 0, 100, 0.3);
    EXPECT_NEAR(-1 / g2.slope, 2.0, 1e-9);  // R
    EXPECT_LT(g2.rms, 1e-9);
    EXPECT_GT(g1.rms, 0.1);
    const LogLinearFit e1 = fit_log_linear(x, expo, err_e, 0, 100, 0.3),
                       e2 = fit_log_linear(x2, expo, err_e, 0, 100, 0.3);
    EXPECT_LT(e1.rms, e2.rms);
    EXPECT_EQ(fit_log_linear(x, expo, err_e, 10, 20, 0.3).points, 0) << "no points in the window";
}

TEST(ReproduceTables, CsvHasThePaperOrderAndTheIssuesColumns) {
    const std::vector<PaperRow> paper = {{"3", "-1", "0.88", "0.92", ""}, {"3", "0", "0.79", "0.86", "0.8"}};
    const std::vector<MeasuredRow> measured = {{0.875, 0.004, 0.915, 0.005, NAN, NAN, 3},
                                               {0.70, 0.004, 0.86, 0.005, 0.80, 0.01, 3}};
    const ItemOutput out = table_output("table1", "Table I", "mass_ratio", paper, measured);
    ASSERT_EQ(out.files.size(), 2u);
    EXPECT_EQ(out.files[0].name, "table1.csv");
    EXPECT_EQ(out.files[0].text,
              "mass_ratio,alpha_t,gamma,gamma_err,gamma_x,gamma_x_err,gamma_r,gamma_r_err,paper_gamma,paper_"
              "gamma_x,"
              "paper_gamma_r\n"
              "3,-1,0.8750,0.0040,0.9150,0.0050,,,0.88,0.92,\n"
              "3,0,0.7000,0.0040,0.8600,0.0050,0.8000,0.0100,0.79,0.86,0.8\n");
    // One claim per printed number (5), the blank gamma_r of smooth disks left out; 0.70 vs 0.79 fails.
    ASSERT_EQ(out.claims.size(), 5u);
    int failed = 0;
    for (const auto& c : out.claims) failed += c.passed ? 0 : 1;
    EXPECT_EQ(failed, 1);
}

TEST(ReproduceFigures, CsvHoldsEveryPlottedPointWithItsError) {
    render::Figure f;
    f.panels.resize(1);
    f.panels[0].plot.x.label = "y / L";
    f.panels[0].plot.y.label = "T";
    render::Series s;
    s.label = "T_x";
    s.x = {0.1, 0.2};
    s.y = {1.5, NAN};
    s.y_err = {0.01, NAN};
    f.panels[0].plot.series.push_back(s);
    EXPECT_EQ(figure_csv(f),
              "panel,panel_title,series,x_label,x,y_label,y,y_err\n1,,T_x,y / L,0.1,T,1.5,0.01\n1,,T_x,y / "
              "L,0.2,T,nan,nan\n");
}

}  // namespace
}  // namespace vg::app::reproduce
