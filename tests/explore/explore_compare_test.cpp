// Compare mode (`compare KEY VALUE`): two worlds from the same run file and seed, the same but for
// one key, advanced in lockstep in simulated time, drawn as two boxes side by side with their
// profiles overlaid (B dashed, in A's colours); a golden of that frame; changes made during the
// comparison reach both worlds; `compare off` drops the second.
#include <cmath>

#include "app/explore/explorer_state.hpp"
#include "tests/support/explore_fixture.hpp"
#include "tests/support/golden_compare.hpp"

namespace vg::app::explore {
namespace {

using vg::testing::expect_golden;
using vg::testing::ExploreTest;
using vg::testing::kMixture;
using vg::testing::kSmallGas;

// The mean of a series' x values (a profile: the quantity at each height).
double mean_x(const render::Series& s) {
    double sum = 0;
    int n = 0;
    for (double x : s.x)
        if (std::isfinite(x)) sum += x, ++n;
    return n > 0 ? sum / n : NAN;
}

TEST_F(ExploreTest, CompareModeDrawsTwoBoxesAndOverlaidProfiles) {
    auto e = open();
    play(*e, "run 5\ncompare restitution.alpha 0.5\ncolor temperature");
    EXPECT_EQ(e->value("compare"), "restitution.alpha=0.5");
    EXPECT_EQ(e->value("time"), "0");  // both worlds start again from the run file at t = 0
    play(*e, "run 30\nscreenshot compare");
    // Lockstep in simulated time: every frame shows both worlds at the same time.
    EXPECT_EQ(e->value("time"), "30");
    EXPECT_EQ(e->value("compare.time"), "30");
    EXPECT_EQ(e->value("restitution.alpha"), "0.9");
    EXPECT_EQ(e->value("compare.restitution.alpha"), "0.5");
    // Eq. (1): the more inelastic world B loses (1 - alpha^2) = 0.75 of the normal energy per
    // collision against 0.19: it is the colder one.
    EXPECT_LT(std::stod(*e->value("compare.T.window")), 0.8 * std::stod(*e->value("T.window")));

    const EngineFrame& f = e->state().frame;
    ASSERT_EQ(f.twin.size(), 1u);
    const render::PlotPanels shown = overlay_plots(f.live.plots, f.twin.front().live.plots);
    for (const render::PlotData& p : shown.profiles) {
        if (!is_plot(p, "T")) continue;
        // T, Tx, Ty of A, then the same three of B, dashed in the same colours.
        ASSERT_EQ(p.series.size(), 6u);
        for (std::size_t k = 0; k < 3; ++k) {
            EXPECT_FALSE(p.series[k].dashed);
            EXPECT_TRUE(p.series[k + 3].dashed);
            EXPECT_EQ(p.series[k + 3].colour, p.series[k].colour);
            EXPECT_EQ(p.series[k + 3].label, p.series[k].label + " (B)");
        }
        EXPECT_LT(mean_x(p.series[3]), mean_x(p.series[0]));  // B's T profile lies left of A's
    }
    expect_golden("compare", e->image());
}

TEST_F(ExploreTest, ChangesDuringACompareReachBothWorldsAndCompareOffDropsTheSecond) {
    auto e = open();
    play(*e, "compare restitution.alpha 0.7\nrun 4\nset gravity 0.05\nrun 2");
    EXPECT_EQ(e->value("gravity"), "0.05");
    EXPECT_EQ(e->value("compare.gravity"), "0.05");
    EXPECT_EQ(e->value("compare.restitution.alpha"), "0.7");  // B keeps its own value of the key
    EXPECT_EQ(e->value("compare.time"), "6");
    // The energy account of each world holds across the change (simulation.hpp).
    EXPECT_LT(std::abs(std::stod(*e->value("compare.energy.residual"))), 1e-9);
    EXPECT_LT(std::abs(std::stod(*e->value("energy.residual"))), 1e-9);
    play(*e, "pause\nstep\nplay");
    EXPECT_EQ(e->value("compare.time"), e->value("time"));  // a step of A takes B to its time
    play(*e, "compare off\nrun 1");
    EXPECT_EQ(e->value("compare"), "off");
    EXPECT_TRUE(e->state().frame.twin.empty());
}

TEST_F(ExploreTest, ACompareThatCannotRunIsRefusedWithWhatToChange) {
    auto e = open();
    EXPECT_THROW(play(*e, "compare off"), ActionError);                    // nothing to stop
    EXPECT_THROW(play(*e, "compare restitution.alpha 1.5"), ActionError);  // out of range
    EXPECT_THROW(play(*e, "compare no.such.key 1"), ActionError);
    EXPECT_EQ(e->value("compare"), "off");
}

}  // namespace
}  // namespace vg::app::explore
