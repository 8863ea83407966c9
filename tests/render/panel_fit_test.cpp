// Issue 14, "every panel can be read on its own", on what the plot widget reports it drew (its
// layout, not pixels): no two tick labels of an axis overlap ("0 0.050.1" in P_yy at 1280x720),
// no title or caption runs past its panel ("restitutio"), a legend goes where it covers the
// fewest data, and points beyond a fixed axis limit are marked as those beyond an autoscaled one.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "render/draw/axis_scale.hpp"
#include "render/draw/obs_plots.hpp"
#include "render/draw/renderer.hpp"
#include "render/draw/text_fit.hpp"
#include "tests/support/context_test.hpp"
#include "tests/support/render_fixture.hpp"

namespace vg::render {
namespace {

// A vibrated mixture's observables as `vibrogas render` plots them: five profiles (P_yy near 0.1
// with two series, A around 0 with negative values), P(c_x) and mu(alpha_1d) with its long title.
PlotPanels mixture_panels(const Snapshot& s) {
    obs::Profiles p;
    p.species_names = {"heavy", "light"};
    const int n = 24;
    p.dy = s.ly / n;
    auto column = [&](const std::string& name, auto f) {
        obs::Column c{name, {}, {}};
        for (int k = 0; k < n; ++k) c.value.push_back(f((k + 0.5) * p.dy));
        p.columns.push_back(c);
    };
    for (int k = 0; k < n; ++k) p.y.push_back((k + 0.5) * p.dy);
    column("rho", [](double y) { return 0.02 + 0.001 * y; });
    column("rho_heavy", [](double y) { return 0.01 + 0.0005 * y; });
    column("rho_light", [](double y) { return 0.01 + 0.0005 * y; });
    column("eta", [](double y) { return 0.015 + 0.0008 * y; });
    column("T", [](double y) { return 1.6 - 0.03 * y; });
    column("Tx", [](double y) { return 1.4 - 0.025 * y; });
    column("Ty", [](double y) { return 1.8 - 0.035 * y; });
    column("A", [](double y) { return 0.4 * std::sin(0.3 * y); });
    column("gamma", [](double y) { return 0.7 + 0.01 * std::sin(y); });
    column("P_yy_measured", [](double y) { return 0.1 + 0.1 * std::sin(y); });
    column("P_yy_eos", [](double y) { return 0.1 + 0.08 * std::cos(y); });
    const obs::PdfTable cx = testing::fixed_cx_table(), mu = testing::fixed_alpha1d_table();
    PlotPanels panels =
        observable_panels(p, 0.015, &cx, &mu, plot_units(WallKind::Sawtooth, WallKind::Sawtooth));
    // The old, longer mu title, which ran past the panel at 1280x720.
    panels.others.back().title = "mu(alpha_1d): pairs' 1-D restitution";
    return panels;
}

// The frame sizes of the goldens and of the layout tests.
const std::pair<int, int> kSizes[] = {{1280, 720},  {1024, 768}, {640, 480}, {480, 800},
                                      {1920, 1080}, {1200, 400}, {480, 300}};

bool overlap(const PixelRect& a, const PixelRect& b) {
    return a.x0 < b.x1 && b.x0 < a.x1 && a.y0 < b.y1 && b.y0 < a.y1;
}
bool drawn(const PixelRect& r) {
    return r.x1 > r.x0;
}
std::string str(const PixelRect& r) {
    return "[" + std::to_string(r.x0) + ", " + std::to_string(r.x1) + "] x [" + std::to_string(r.y0) + ", " +
           std::to_string(r.y1) + "]";
}

class PanelFit : public testing::ContextTest {};

void expect_apart(const std::vector<PixelRect>& boxes, const std::string& what) {
    for (std::size_t k = 1; k < boxes.size(); ++k)
        EXPECT_FALSE(overlap(boxes[k - 1], boxes[k])) << what << ": labels " << k - 1 << " and " << k << " "
                                                      << str(boxes[k - 1]) << " " << str(boxes[k]);
}

// No two tick labels of any axis overlap: the plot panels' and the box's own axes, at every size.
TEST_F(PanelFit, NoTwoTickLabelsOfAnAxisOverlapAtAnySize) {
    const Snapshot s = testing::fixed_state();
    for (const PlotPanels& panels : {mixture_panels(s), testing::fixed_panels(s.ly)}) {
        for (const auto& [w, h] : kSizes) {
            SCOPED_TRACE(std::to_string(w) + "x" + std::to_string(h));
            RendererOptions o;
            o.width = w;
            o.height = h;
            Renderer renderer(o);
            Image image;
            renderer.render(s, FrameInfo{}, panels, image);
            if (w >= 640) {
                EXPECT_FALSE(renderer.profiles_drawn().empty());
            }
            for (const auto* list : {&renderer.profiles_drawn(), &renderer.others_drawn()}) {
                for (std::size_t k = 0; k < list->size(); ++k) {
                    const PlotDrawn& d = (*list)[k];
                    const std::string name =
                        (list == &renderer.profiles_drawn() ? "profile " : "other ") + std::to_string(k);
                    EXPECT_EQ(d.x_tick_boxes.size(), d.x_ticks.size()) << name;
                    if (!d.x_ticks.empty()) {
                        EXPECT_GE(d.x_ticks.size(), 2u) << name;
                    }
                    expect_apart(d.x_tick_boxes, name + " x");
                    expect_apart(d.y_tick_boxes, name + " y");
                }
            }
            expect_apart(renderer.box_x_tick_boxes(), "the box's width axis");
            expect_apart(renderer.box_y_tick_boxes(), "the box's height axis");
        }
    }
}

// P_yy at 1280x720 read "0 0.050.1": its three labels now keep clear, in units of a power of ten
// when plain ones are too wide, said in the x label.
TEST_F(PanelFit, PyyAt1280x720HasThreeSeparateLabels) {
    const Snapshot s = testing::fixed_state();
    RendererOptions o;
    Renderer renderer(o);
    Image image;
    renderer.render(s, FrameInfo{}, mixture_panels(s), image);
    ASSERT_EQ(renderer.profiles_drawn().size(), 5u);
    const PlotDrawn& pyy = renderer.profiles_drawn()[4];
    EXPECT_GE(pyy.x_ticks.size(), 3u);
    expect_apart(pyy.x_tick_boxes, "P_yy");
    for (std::size_t k = 1; k < pyy.x_tick_boxes.size(); ++k)
        EXPECT_GE(pyy.x_tick_boxes[k].x0 - pyy.x_tick_boxes[k - 1].x1, 4.0f) << "a gap between labels";
}

// No title, span or x label line runs past its panel: cut with "..." where it does not fit. A
// title starts at the panel's left edge and must end by its right edge; an x label stays in its
// column (the panel and half the gap to each neighbour); everything stays in the frame.
TEST_F(PanelFit, NoTitleOrCaptionRunsPastItsPanel) {
    const Snapshot s = testing::fixed_state();
    for (const auto& [w, h] : kSizes) {
        SCOPED_TRACE(std::to_string(w) + "x" + std::to_string(h));
        RendererOptions o;
        o.width = w;
        o.height = h;
        Renderer renderer(o);
        Image image;
        PlotPanels panels = mixture_panels(s);
        set_span(panels, "t = 2000..2030, 300 samples");
        renderer.render(s, FrameInfo{}, panels, image);
        const FrameLayout& f = renderer.frame_layout();
        const float u = f.ui_scale, gap = f.profile_gap;
        auto check = [&](const PlotDrawn& d, const PixelRect& r, float lo, float hi,
                         const std::string& name) {
            for (const PixelRect& t : {d.title_box, d.span_box}) {
                if (!drawn(t)) continue;
                EXPECT_GE(t.x0, r.x0 - u) << name << " title row " << str(t);
                EXPECT_LE(t.x1, r.x1 + u) << name << " title row " << str(t);
            }
            for (const PixelRect& t : d.x_label_boxes) {
                EXPECT_GE(t.x0, lo) << name << " x label " << str(t);
                EXPECT_LE(t.x1, hi) << name << " x label " << str(t);
                EXPECT_LE(t.y1, static_cast<float>(h)) << name << " x label " << str(t);
            }
        };
        for (std::size_t k = 0; k < renderer.profiles_drawn().size(); ++k) {
            const PixelRect& r = f.profiles[k];
            const float half = f.profile_tick_labels ? 4 * u : 0.5f * gap;
            check(renderer.profiles_drawn()[k], r, r.x0 - half, r.x1 + half, "profile " + std::to_string(k));
        }
        for (std::size_t k = 0; k < renderer.others_drawn().size(); ++k) {
            const PixelRect& r = f.others[k];
            check(renderer.others_drawn()[k], r, r.x0, r.x1, "other " + std::to_string(k));
        }
        for (const PixelRect& c : renderer.captions_drawn()) {
            EXPECT_GE(c.x0, 0.0f) << str(c);
            EXPECT_LE(c.x1, static_cast<float>(w)) << str(c);
            EXPECT_LE(c.y1, static_cast<float>(h)) << str(c);
        }
        // mu(alpha_1d)'s long title: cut, not run past the panel (at 1280x720 it ended "restitutio").
        if (renderer.others_drawn().size() == 2) {
            EXPECT_TRUE(drawn(renderer.others_drawn()[1].title_box));
        }
    }
}

TEST(TextFit, AnEllipsisCutsTextThatDoesNotFit) {
    auto chars = [](const std::string& s) { return static_cast<float>(s.size()); };
    EXPECT_EQ(ellipsized("restitution", 20, chars), "restitution");
    EXPECT_EQ(ellipsized("pairs' 1-D restitution", 12, chars), "pairs' 1-...");
    EXPECT_EQ(ellipsized("ab, cd", 6, chars), "ab, cd");
    EXPECT_EQ(ellipsized("ab, cdef", 7, chars), "ab...");  // no ", ..." dangling
    EXPECT_EQ(ellipsized("abc", 2, chars), "");
}

TEST(TextFit, PathsAreShortenedFromTheLeft) {
    auto within = [](std::size_t n) { return [n](const std::string& s) { return s.size() <= n; }; };
    const std::string caption = "final profiles of run runs/alpha/default, t = 1..2";
    EXPECT_EQ(shortened_paths(caption, within(80)), caption);
    EXPECT_EQ(shortened_paths(caption, within(49)), "final profiles of run .../alpha/default, t = 1..2");
    EXPECT_EQ(shortened_paths(caption, within(48)), "final profiles of run .../default, t = 1..2");
    // Never shorter than the last component: the shortest there is.
    EXPECT_EQ(shortened_paths(caption, within(10)), "final profiles of run .../default, t = 1..2");
    EXPECT_EQ(shortened_paths("no path here", within(3)), "no path here");
}

TEST(LabelSpans, NeighboursCloserThanTheGapCollide) {
    const std::vector<LabelSpan> spans = place_labels({10, 40, 70}, {20, 20, 20}, 0, 75);
    ASSERT_EQ(spans.size(), 3u);
    EXPECT_FLOAT_EQ(spans[0].lo, 0.0f);
    EXPECT_FLOAT_EQ(spans[2].hi, 75.0f) << "kept inside the room";
    EXPECT_FALSE(labels_collide(spans, 5));
    EXPECT_TRUE(labels_collide(spans, 11));
}

// A panel whose data fill its top-right corner (where the legend went) gets its legend in another
// corner, covering none of them.
TEST_F(PanelFit, TheLegendGoesToTheCornerWithTheFewestData) {
    const Snapshot s = testing::fixed_state();
    PlotPanels panels;
    PlotData d{"rising", {"x", AxisScale::Linear, 0.0, 1.0}, {"y", AxisScale::Linear, 0.0, 1.0}, {}};
    Series a{"first", {}, {}, 0, true, true, false, {}}, b{"second", {}, {}, 0, true, true, false, {}};
    // A cloud of points in the top-right quarter and a line along the top.
    for (int i = 0; i <= 20; ++i) {
        for (int j = 0; j <= 10; ++j) {
            a.x.push_back(0.55 + 0.45 * i / 20.0);
            a.y.push_back(0.55 + 0.45 * j / 10.0);
        }
        b.x.push_back(i / 20.0);
        b.y.push_back(0.98);
    }
    a.line = false;
    d.series = {a, b};
    panels.others.push_back(d);
    RendererOptions o;
    o.width = 1280;
    o.height = 720;
    Renderer renderer(o);
    Image image;
    renderer.render(s, FrameInfo{}, panels, image);
    ASSERT_EQ(renderer.others_drawn().size(), 1u);
    const PlotDrawn& p = renderer.others_drawn()[0];
    ASSERT_EQ(p.legend_entries, 2);
    const PixelRect& r = renderer.frame_layout().others[0];
    EXPECT_EQ(p.legend_covers, 0);
    EXPECT_GT(p.legend_box.y0, 0.5f * (r.y0 + r.y1))
        << "a bottom corner: the top is full " << str(p.legend_box);
}

// Fig. 13 of `vibrogas reproduce`: T_1 rises into both top corners, and flat curves fill the
// bottom ones; the legend covered T_1 at the top right. An autoscaled top is raised until the
// top-right corner is free: the legend covers no data.
TEST_F(PanelFit, WhenEveryCornerHoldsDataAnAutoscaledTopMakesRoomForTheLegend) {
    const Snapshot s = testing::fixed_state();
    PlotPanels panels;
    PlotData d{
        "(a) profiles", {"height y / L", AxisScale::Linear, 0.0, 1.0}, {"", AxisScale::Linear, {}, {}}, {}};
    Series t1{"T_1 (heavy)", {}, {}, 0, true, true, false, {}}, t2{"T_2", {}, {}, 0, true, true, false, {}},
        e1{"eta_1", {}, {}, 0, true, false, false, {}}, e2{"eta_2", {}, {}, 0, true, false, false, {}};
    for (int k = 0; k <= 40; ++k) {
        const double y = k / 40.0;
        for (Series* x : {&t1, &t2, &e1, &e2}) x->x.push_back(y);
        t1.y.push_back(0.9 + 8 * (y - 0.5) * (y - 0.5));
        t2.y.push_back(0.7 + 4 * (y - 0.5) * (y - 0.5));
        e1.y.push_back(0.1 + 0.3 * y * (1 - y));
        e2.y.push_back(0.12 + 0.25 * y * (1 - y));
    }
    d.series = {t1, t2, e1, e2};
    panels.others.push_back(d);
    RendererOptions o;
    Renderer renderer(o);
    Image image;
    renderer.render(s, FrameInfo{}, panels, image);
    ASSERT_EQ(renderer.others_drawn().size(), 1u);
    const PlotDrawn& p = renderer.others_drawn()[0];
    ASSERT_EQ(p.legend_entries, 4);
    EXPECT_EQ(p.legend_covers, 0) << str(p.legend_box);
}

// Issue 14: points beyond an autoscaled end were marked, points beyond a fixed limit (a run file's
// or the panel's) vanished. Both are marked now; a reference curve (the Gaussian) is not data.
TEST_F(PanelFit, PointsBeyondAFixedLimitAreMarkedOffScale) {
    const Snapshot s = testing::fixed_state();
    PlotPanels panels;
    PlotData d{"fixed", {"x", AxisScale::Linear, 0.0, 1.0}, {"P", AxisScale::Log, 1e-3, 1.0}, {}};
    Series data{"data", {0.2, 0.5, 1.5, 0.7}, {0.5, 1e-5, 0.5, 0.1}, 0, false, true, false, {}};
    Series model{"model", {-1, 0.5, 2}, {1e-6, 0.5, 1e-6}, 0x555555, true, false, true, {}, {}, true};
    d.series = {data, model};
    panels.others.push_back(d);
    RendererOptions o;
    Renderer renderer(o);
    Image image;
    renderer.render(s, FrameInfo{}, panels, image);
    ASSERT_EQ(renderer.others_drawn().size(), 1u);
    EXPECT_EQ(renderer.others_drawn()[0].off_scale, 2) << "x = 1.5 beyond x <= 1, P = 1e-5 below 1e-3";
}

}  // namespace
}  // namespace vg::render
