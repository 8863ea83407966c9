// The figures of `vibrogas reproduce` drawn from fixed synthetic data (no run) against goldens in
// tests/golden/reproduce/, so a change in the plot drawing or in a figure's layout shows.
// VIBROGAS_UPDATE_GOLDENS=1 rewrites them (look at every image before committing).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>

#include "app/reproduce/registry.hpp"
#include "render/output/image_diff.hpp"
#include "render/output/png_io.hpp"
#include "tests/support/context_test.hpp"

namespace vg::app::reproduce {
namespace {

constexpr render::ImageTolerance kTolerance{2, 0.001};

const Item& item(const std::string& id) {
    for (const Item& it : paper_items())
        if (it.id == id) return it;
    throw std::runtime_error("no item " + id);
}

obs::Column col(const std::string& name, const std::vector<double>& x, double (*f)(double), double rel_err) {
    obs::Column c{name, {}, {}};
    for (double v : x) {
        c.value.push_back(f(v));
        c.error.push_back(rel_err * std::fabs(f(v)));
    }
    return c;
}

// A Fig. 3-like gas: T(y) a cosh, the anisotropy high at the walls and flat in the middle.
PointData fig3_point() {
    PointData p;
    p.ly = 100;
    ResultTable t;
    t.x_name = "y";
    for (int i = 0; i < 50; ++i) t.x.push_back((i + 0.5) * 2);
    auto T = [](double y) { return 1.1 * std::cosh((y - 50) / 30); };
    auto A = [](double y) { return 0.05 + 0.35 * std::exp(-std::min(y, 100 - y) / 6); };
    t.columns.push_back(col(
        "T", t.x, +[](double y) { return 1.1 * std::cosh((y - 50) / 30); }, 0.01));
    t.columns.push_back(col(
        "A", t.x, +[](double y) { return 0.05 + 0.35 * std::exp(-std::min(y, 100 - y) / 6); }, 0.05));
    obs::Column tx{"Tx", {}, {}}, ty{"Ty", {}, {}};
    for (double y : t.x) {
        tx.value.push_back(T(y) * (1 - A(y)));
        ty.value.push_back(T(y) * (1 + A(y)));
        tx.error.push_back(0.01 * T(y));
        ty.error.push_back(0.01 * T(y));
    }
    t.columns.push_back(tx);
    t.columns.push_back(ty);
    p.tables["profiles.csv"] = t;
    return p;
}

// mu(alpha_1d): a peak at alpha with an alpha^-2 tail, as Fig. 8.
PointData fig8_point(double alpha, double scale) {
    PointData p;
    ResultTable lin;
    lin.x_name = "alpha_1d";
    obs::Column mu{"mu", {}, {}};
    for (int i = 0; i < 400; ++i) {
        const double a = -10 + (i + 0.5) * 0.05;
        lin.x.push_back(a);
        const double v = scale * (0.6 * std::exp(-std::pow((a - alpha) / 0.08, 2)) + 0.2 / (1 + a * a));
        mu.value.push_back(v);
        mu.error.push_back(0.02 * v);
    }
    lin.columns.push_back(mu);
    ResultTable tail;
    tail.x_name = "alpha_1d";
    obs::Column tm{"mu", {}, {}};
    for (double a = 2.2; a < 50; a *= 1.22) {
        tail.x.push_back(a);
        tm.value.push_back(scale * 0.25 / (a * a));
        tm.error.push_back(0.03 * scale * 0.25 / (a * a));
    }
    tail.columns.push_back(tm);
    p.tables["distributions/alpha1d.csv"] = lin;
    p.tables["distributions/alpha1d_tail.csv"] = tail;
    p.summary = {
        {"alpha1d", {{"tail_exponent", -2.0}, {"tail_exponent_error", 0.02}, {"fraction_above_1", 0.27}}}};
    return p;
}

class ReproduceGolden : public vg::testing::ContextTest {
  protected:
    void check(const PlotFile& plot) {
        render::FigureRenderer figures(plot.width, plot.height);
        render::Image image;
        figures.render(plot.figure, image);
        const std::string golden = std::string(VIBROGAS_GOLDEN_DIR) + "/reproduce/" + plot.name + ".png";
        const char* update = std::getenv("VIBROGAS_UPDATE_GOLDENS");
        if (update != nullptr && std::string(update) == "1") {
            std::filesystem::create_directories(std::filesystem::path(golden).parent_path());
            render::write_png(golden, image, 9);
            GTEST_SKIP() << "regenerated " << golden;
        }
        ASSERT_TRUE(std::filesystem::exists(golden)) << golden << " is missing (VIBROGAS_UPDATE_GOLDENS=1)";
        const render::Image expected = render::read_png(golden);
        ASSERT_EQ(expected.width, image.width);
        ASSERT_EQ(expected.height, image.height);
        const render::ImageDiff d = render::compare_images(image, expected, kTolerance);
        if (!d.matches) {
            const std::string out = std::string(VIBROGAS_TEST_OUTPUT_DIR) + "/reproduce_" + plot.name;
            render::write_png(out + ".actual.png", image);
            render::write_png(out + ".diff.png", d.heatmap);
            ADD_FAILURE() << plot.name << ": " << d.differing << " pixels differ; see " << out
                          << ".actual.png";
        }
    }
};

TEST_F(ReproduceGolden, Fig3TemperaturesAndAnisotropyFromFixedProfiles) {
    Inputs in;
    in["fig3"].points.push_back(fig3_point());
    const ItemOutput out = item("fig3").build(in);
    ASSERT_EQ(out.plots.size(), 1u);
    for (const Claim& c : out.claims) EXPECT_TRUE(c.passed) << c.statement << ": " << c.measured;
    check(out.plots[0]);
}

TEST_F(ReproduceGolden, Fig8Alpha1dWithItsInverseSquareTail) {
    Inputs in;
    const char* names[] = {"fig8", "fig8-alpha0.8", "fig8-rough", "fig8-dilute"};
    const double alphas[] = {0.9, 0.8, 0.9, 0.9}, scales[] = {1.0, 0.95, 1.05, 1.0};
    for (int k = 0; k < 4; ++k) in[names[k]].points.push_back(fig8_point(alphas[k], scales[k]));
    const ItemOutput out = item("fig8").build(in);
    ASSERT_EQ(out.plots.size(), 1u);
    for (const Claim& c : out.claims) EXPECT_TRUE(c.passed) << c.statement << ": " << c.measured;
    check(out.plots[0]);
}

}  // namespace
}  // namespace vg::app::reproduce
