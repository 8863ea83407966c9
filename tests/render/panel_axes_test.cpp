// Issue 14, "every panel can be read on its own" and "honest autoscale", on whole frames: every
// axis of every panel in the golden configurations carries at least three tick labels (and the
// box's own axes too), the panels made from the observables state their units, and one slice of
// few samples is marked off scale instead of squashing its panel.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "render/draw/obs_plots.hpp"
#include "render/draw/renderer.hpp"
#include "tests/support/context_test.hpp"
#include "tests/support/render_fixture.hpp"

namespace vg::render {
namespace {

class PanelAxes : public testing::ContextTest {};

// A vibrated mixture's profiles as the observables give them (24 slices of the fixed state's
// box): P_yy flat near 0.095 (it once showed the one label "0.08"), gamma ~0.7 but 17 in a wall
// slice that holds almost no heavy disk.
obs::Profiles mixture_profiles(double ly) {
    obs::Profiles p;
    p.species_names = {"heavy", "light"};
    const int n = 24;
    p.dy = ly / n;
    auto column = [&](const std::string& name, auto f) {
        obs::Column c{name, {}, {}};
        for (int k = 0; k < n; ++k) c.value.push_back(f(k, (k + 0.5) * p.dy));
        p.columns.push_back(c);
    };
    for (int k = 0; k < n; ++k) p.y.push_back((k + 0.5) * p.dy);
    column("rho", [](int, double y) { return 0.02 + 0.001 * y; });
    column("rho_heavy", [](int k, double y) { return k == 0 ? 0.0002 : 0.01 + 0.0005 * y; });
    column("rho_light", [](int, double y) { return 0.01 + 0.0005 * y; });
    column("eta", [](int, double y) { return 0.015 + 0.0008 * y; });
    column("T", [](int, double y) { return 1.6 - 0.03 * y; });
    column("Tx", [](int, double y) { return 1.4 - 0.025 * y; });
    column("Ty", [](int, double y) { return 1.8 - 0.035 * y; });
    column("A", [](int, double y) { return 0.12 - 0.003 * y; });
    column("gamma", [](int k, double y) { return k == 0 ? 17.0 : 0.7 + 0.01 * std::sin(y); });
    column("P_yy_measured", [](int, double y) { return 0.095 + 0.002 * std::sin(y); });
    column("P_yy_eos", [](int, double y) { return 0.094 + 0.003 * std::cos(y); });
    return p;
}

PlotPanels observed_panels(const Snapshot& s) {
    const obs::PdfTable cx = testing::fixed_cx_table(), mu = testing::fixed_alpha1d_table();
    return observable_panels(mixture_profiles(s.ly), 0.015, &cx, &mu, plot_units(s.bottom, s.top));
}

struct Config {
    std::string name;
    int width, height;
    PlotPanels panels;
};

// The golden configurations (tests/golden: the colour modes' 480x300 frames without plots, the
// plots golden's 1200x400 with the fixture's panels), and the observables' panels at the frame
// sizes of the layout tests.
std::vector<Config> golden_configs(const Snapshot& s) {
    std::vector<Config> c{{"colour-mode goldens", 480, 300, {}},
                          {"plots golden", 1200, 400, testing::fixed_panels(s.ly)}};
    for (auto [w, h] : {std::pair{1280, 720}, {1920, 1080}, {1024, 768}, {640, 480}, {1200, 400}})
        c.push_back({"observables " + std::to_string(w) + "x" + std::to_string(h), w, h, observed_panels(s)});
    return c;
}

TEST_F(PanelAxes, EveryAxisOfEveryGoldenPanelHasAtLeastThreeTickLabels) {
    const Snapshot s = testing::fixed_state();
    for (const Config& c : golden_configs(s)) {
        SCOPED_TRACE(c.name);
        RendererOptions o;
        o.width = c.width;
        o.height = c.height;
        Renderer renderer(o);
        Image image;
        renderer.render(s, FrameInfo{}, c.panels, image);
        EXPECT_GE(renderer.box_x_ticks().size(), 3u) << "the box's width axis";
        EXPECT_GE(renderer.box_y_ticks().size(), 3u) << "the box's height axis";
        if (!c.panels.empty()) {
            EXPECT_FALSE(renderer.profiles_drawn().empty() && renderer.others_drawn().empty());
        }
        for (const auto* drawn : {&renderer.profiles_drawn(), &renderer.others_drawn()}) {
            for (std::size_t k = 0; k < drawn->size(); ++k) {
                const PlotDrawn& d = (*drawn)[k];
                if (d.x_ticks.empty() && d.y_ticks.empty()) continue;  // no room for that panel
                EXPECT_GE(d.x_ticks.size(), 3u)
                    << (drawn == &renderer.profiles_drawn() ? "profile " : "other ") << k;
                EXPECT_GE(d.y_ticks.size(), 3u)
                    << (drawn == &renderer.profiles_drawn() ? "profile " : "other ") << k;
            }
        }
    }
}

// The panels made from the observables say their units: heights in sigma, temperatures and
// pressures in m v0^2 with a vibrating wall, in T0 between thermal walls; mu(alpha_1d) says what
// it is, and its x range follows the data inside the run's alpha1d_range (-10..10 here), not a
// fixed -1..3.
TEST_F(PanelAxes, TheObservablesPanelsStateTheirUnitsAndMuItsMeaning) {
    Snapshot s = testing::fixed_state();
    s.bottom = WallKind::Sawtooth;
    PlotPanels p = observed_panels(s);
    ASSERT_EQ(p.profiles.size(), 5u);
    EXPECT_EQ(p.profiles[0].y.label, "y (sigma)");
    EXPECT_EQ(p.profiles[1].x.label, "T, Tx, Ty (mv0^2)");
    EXPECT_EQ(p.profiles[4].x.label, "P_yy (mv0^2/sigma^2)");
    s.bottom = s.top = WallKind::Thermal;
    p = observed_panels(s);
    EXPECT_EQ(p.profiles[1].x.label, "T, Tx, Ty (T0)");
    ASSERT_EQ(p.others.size(), 2u);
    const PlotData& mu = p.others[1];
    EXPECT_NE(mu.title.find("restitution"), std::string::npos) << mu.title;
    ASSERT_TRUE(mu.x.min && mu.x.max);
    EXPECT_LT(*mu.x.min, 0.0);  // the data's left wing, not the table's -10
    EXPECT_GT(*mu.x.min, -5.0);
    EXPECT_GT(*mu.x.max, 3.0);  // the alpha^-2 tail beyond the old fixed 3
    EXPECT_LE(*mu.x.max, 10.0);
}

// Issue 14: the gamma panel ran to 12-20 for one wall slice while the bulk gamma is ~0.7. The
// slice with almost no heavy disk leaves the scale, and is marked at the edge, not hidden.
TEST_F(PanelAxes, OneWallSliceOfFewSamplesIsMarkedOffScaleAndDoesNotSquashGamma) {
    const Snapshot s = testing::fixed_state();
    const PlotPanels panels = observed_panels(s);
    RendererOptions o;
    o.width = 1920;
    o.height = 1080;
    Renderer renderer(o);
    Image image;
    renderer.render(s, FrameInfo{}, panels, image);
    ASSERT_EQ(renderer.profiles_drawn().size(), 5u);
    const PlotDrawn& gamma = renderer.profiles_drawn()[3];
    ASSERT_FALSE(gamma.x_ticks.empty());
    EXPECT_EQ(gamma.off_scale, 1) << "the wall slice, marked";
    EXPECT_LT(std::stod(gamma.x_ticks.back()), 2.0) << "the scale of the bulk gamma, ~0.7";
    for (std::size_t k : {0u, 1u, 2u, 4u}) EXPECT_EQ(renderer.profiles_drawn()[k].off_scale, 0) << k;
}

// A span caption says which stretch of time a panel averages; two ends that print alike would
// claim a span of zero.
TEST(AveragingSpan, TellsItsEndsApartEvenWhenTheSpanIsShortLateInARun) {
    EXPECT_EQ(averaging_span(2000.0, 2030.0, 300), "t = 2000..2030, 300 samples");
    EXPECT_EQ(averaging_span(1005.36, 1005.41, 21), "t = 1005.36..1005.41, 21 samples");
    EXPECT_EQ(averaging_span(12.5, 12.5, 1), "t = 12.5..12.5, 1 sample");
}

}  // namespace
}  // namespace vg::render
