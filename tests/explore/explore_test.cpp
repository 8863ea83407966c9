// Scripted explorer sessions against goldens (tests/golden/explore/) and against numbers: the
// panel open and closed, a live alpha change (colouring and T profile), a plot switched off, a
// click on a disk opening its inspector, clicks and keys reaching the widgets through ImGui, and
// the same script giving the same frames.
#include <cmath>

#include "app/explore/explorer_state.hpp"
#include "tests/support/explore_fixture.hpp"
#include "tests/support/golden_compare.hpp"

namespace vg::app::explore {
namespace {

using vg::testing::expect_golden;
using vg::testing::ExploreTest;
using vg::testing::kMixture;

// The mean of the T series of the "T, Tx, Ty" profile panel (its x values: T at each height).
double mean_profile_t(const render::PlotPanels& panels) {
    for (const render::PlotData& p : panels.profiles) {
        if (!is_plot(p, "T")) continue;
        for (const render::Series& s : p.series) {
            if (s.label != "T") continue;
            double sum = 0;
            int n = 0;
            for (double x : s.x)
                if (std::isfinite(x)) sum += x, ++n;
            return n > 0 ? sum / n : NAN;
        }
    }
    return NAN;
}

// `screenshot NAME` writes OUT/NAME.png; a NAME that already ends in .png is not given a second one.
TEST_F(ExploreTest, AScreenshotIsNamePngWithOrWithoutTheSuffix) {
    auto e = open();
    play(*e, "screenshot plain\nscreenshot given.png");
    EXPECT_TRUE(std::filesystem::exists(dir_ / "plain.png"));
    EXPECT_TRUE(std::filesystem::exists(dir_ / "given.png"));
    EXPECT_FALSE(std::filesystem::exists(dir_ / "given.png.png"));
}

TEST_F(ExploreTest, ThePanelOpenAndClosed) {
    auto e = open();
    play(*e, "run 10\nscreenshot open");
    EXPECT_EQ(e->value("panel"), "open");
    expect_golden("panel_open", e->image());
    play(*e, "panel closed\nscreenshot closed");
    EXPECT_EQ(e->value("panel"), "closed");
    expect_golden("panel_closed", e->image());
    // Closed, the scene takes the panel's strip: the frame's right edge is the scene's white there.
    const std::uint8_t* p = e->image().at(950, 270);
    EXPECT_EQ(p[0], 255);
    EXPECT_EQ(p[1], 255);
}

TEST_F(ExploreTest, SettingAlphaToHalfCoolsTheGasItsTProfileAndItsTemperatureColours) {
    auto cool = open(), warm = open();
    const char* const start = "run 20\ncolor temperature";
    play(*cool, start);
    play(*warm, start);
    play(*cool, "set restitution.alpha 0.5");
    EXPECT_EQ(cool->value("restitution.alpha"), "0.5");
    ASSERT_EQ(cool->state().frame.log.size(), 1u);
    EXPECT_EQ(cool->state().frame.log[0].time, 20.0);
    EXPECT_EQ(cool->state().frame.log[0].change, "restitution.alpha = 0.5");
    EXPECT_EQ(cool->value("window.start"), "20");  // the change ended the averaging window
    play(*cool, "run 40\nscreenshot alpha05");
    play(*warm, "run 40");
    // Eq. (1): four times the loss per collision at alpha = 0.5 (1 - alpha^2 = 0.75 against 0.19):
    // the gas the walls heat settles much colder.
    const double t_cool = std::stod(*cool->value("T.window")), t_warm = std::stod(*warm->value("T.window"));
    EXPECT_LT(t_cool, 0.7 * t_warm);
    EXPECT_LT(mean_profile_t(cool->state().frame.live.plots),
              0.7 * mean_profile_t(warm->state().frame.live.plots));
    expect_golden("alpha_05_temperature", cool->image());
}

TEST_F(ExploreTest, PlotOffRemovesThatPlot) {
    auto e = open();
    play(*e, "run 10\nplot T off\nplot A off\nscreenshot plots");
    EXPECT_EQ(e->value("plot.T"), "off");
    const render::PlotPanels shown = shown_plots(e->state().frame.live.plots, e->state().plots_off);
    EXPECT_EQ(shown.profiles.size(), e->state().frame.live.plots.profiles.size() - 2);
    for (const auto& p : shown.profiles) EXPECT_FALSE(is_plot(p, "T") || is_plot(p, "A"));
    expect_golden("plots_T_A_off", e->image());  // two profiles left: the distributions get their column
}

TEST_F(ExploreTest, AClickOnADiskOpensItsInspectorWithThatDisksValues) {
    auto e = open(kMixture);
    play(*e, "run 10\npause");
    const Snapshot& s = e->state().frame.live.snapshot;
    std::uint32_t big = 0;
    while (s.species[s.species_of[big]].name != "big") ++big;
    const Vec2 r = s.position[big];
    e->apply(act::Click{r.x, r.y});
    EXPECT_EQ(e->value("selected"), std::to_string(big));
    EXPECT_EQ(e->value("selected.species"), "big");
    EXPECT_DOUBLE_EQ(std::stod(*e->value("selected.x")), r.x);
    EXPECT_DOUBLE_EQ(std::stod(*e->value("selected.vx")), s.velocity[big].x);
    const auto& d = e->state().frame.selected;
    ASSERT_TRUE(d.has_value());
    EXPECT_NEAR(d->kinetic_energy,
                0.5 * (4.0 * (s.velocity[big].x * s.velocity[big].x + s.velocity[big].y * s.velocity[big].y) +
                       0.5 * 4.0 * 4.0 / 4.0 * s.omega[big] * s.omega[big]),
                1e-12);
    play(*e, "step\nstep\nscreenshot inspector");
    expect_golden("inspector", e->image());
    // The disk stays selected as it moves, and the history fills from the engine's collision records.
    play(*e, "play\nrun 20");
    EXPECT_EQ(e->value("selected"), std::to_string(big));
    EXPECT_GT(std::stod(*e->value("selected.collisions")), 0);
    play(*e, "key escape");  // the inspector's shortcut: deselect
    EXPECT_EQ(e->value("selected"), "none");
}

TEST_F(ExploreTest, ClicksAndKeysReachTheWidgetsThroughImGui) {
    auto e = open();
    play(*e, "run 2");
    EXPECT_EQ(e->value("playing"), "true");
    play(*e, "click-pixel 728 53");  // the panel's pause button at 960x540
    EXPECT_EQ(e->value("playing"), "false");
    play(*e, "key space");
    EXPECT_EQ(e->value("playing"), "true");
    play(*e, "key c");  // next colour mode
    EXPECT_EQ(e->value("color"), "temperature");
    play(*e, "key p");
    EXPECT_EQ(e->value("panel"), "closed");
    // A paused world waits through `run`; `step` advances it by one collision.
    play(*e, "key p\npause\nrun 5");
    EXPECT_EQ(e->value("time"), "2");
    const double c = std::stod(*e->value("collisions"));
    play(*e, "step");
    EXPECT_EQ(std::stod(*e->value("collisions")), c + 1);
}

TEST_F(ExploreTest, TheSameScriptGivesTheSameFrames) {
    const char* const script = "run 5\nset restitution.alpha 0.7\ncolor speed\nrun 5\nclick 20 20\nrun 2";
    auto a = open();
    play(*a, script);
    const render::Image first = a->image();
    a.reset();
    auto b = open();
    play(*b, script);
    EXPECT_EQ(first.rgba, b->image().rgba);
}

}  // namespace
}  // namespace vg::app::explore
