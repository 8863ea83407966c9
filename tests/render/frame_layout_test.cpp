// The frame around the box at sizes other than 1280x720: the header wraps inside narrow frames,
// profile labels stay in their own column, profile grid lines continue the box's height ticks, and
// a profile point between empty slices still shows. Checks on pixels of hand-built states.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <string>
#include <vector>

#include "render/draw/renderer.hpp"
#include "render/output/png_io.hpp"
#include "tests/support/context_test.hpp"

namespace vg::render {
namespace {

constexpr int kMarginPx = 8;  // draw/renderer.cpp's margin at the frame's right edge

// Text and frame lines are drawn in one ink colour, (40, 40, 40); anti-aliased text is darker
// than the light backgrounds, whatever its exact shade.
bool inky(const std::uint8_t* p) {
    return p[0] < 160 && p[1] < 160 && p[2] < 160;
}
// A panel's frame: the ink itself, not a blend of crossing series lines.
bool is_ink(const std::uint8_t* p) {
    return std::abs(p[0] - 40) <= 4 && std::abs(p[1] - 40) <= 4 && std::abs(p[2] - 40) <= 4;
}
// Grid lines are light grey, (225, 225, 225), blended over the white panel where they straddle rows.
bool is_grid(const std::uint8_t* p) {
    return p[0] == p[1] && p[1] == p[2] && p[0] >= 200 && p[0] < 250;
}

FrameInfo busy_info() {
    FrameInfo info;
    info.collision_frequency = 123.456;
    info.time_unit = "sigma/v0";
    info.parameters = "eta0 = 0.04   alpha = 0.9   seed = 1";
    return info;
}

RendererOptions sized(int width, int height) {
    RendererOptions o;
    o.width = width;
    o.height = height;
    return o;
}

// One profile panel with a single series of these points (x in [0, 1]).
PlotPanels one_profile(std::vector<double> x, std::vector<double> y, bool line = true,
                       std::uint32_t colour = 0) {
    PlotPanels p;
    Series s{"", std::move(x), std::move(y), colour, line, false, false, {}};
    p.profiles.push_back({"", {"x", AxisScale::Linear, 0.0, 1.0}, {"y", AxisScale::Linear, {}, {}}, {s}});
    return p;
}

class FrameLayout : public testing::ContextTest {};

// Below about 1000 px the header ran off the right edge. It wraps into lines inside the margins,
// the box below them; at 1280 px it is the one line it always was.
TEST_F(FrameLayout, HeaderWrapsInsideNarrowFramesAndStaysOneLineAt1280) {
    for (const auto& [w, h] : {std::pair{480, 300}, {640, 480}, {800, 450}, {960, 540}, {1280, 720}}) {
        SCOPED_TRACE(std::to_string(w) + "x" + std::to_string(h));
        Renderer renderer(sized(w, h));
        Image image;
        renderer.render(testing::fixed_state(), busy_info(), testing::fixed_panels(24.0), image);
        const BoxLayout& box = renderer.box_layout();
        const int header_bottom = static_cast<int>(box.top - box.wall_px) - kMarginPx;
        int ink_rows = 0, last_ink_row = -1;
        for (int y = 0; y < header_bottom; ++y) {
            for (int x = w - kMarginPx; x < w; ++x)
                EXPECT_FALSE(inky(image.at(x, y))) << "text in the margin at " << x << ", " << y;
            bool any = false;
            for (int x = 0; x < w && !any; ++x) any = inky(image.at(x, y));
            if (any) ++ink_rows, last_ink_row = y;
        }
        EXPECT_GT(ink_rows, 0);
        EXPECT_LT(last_ink_row, header_bottom) << "the header clears the box";
        if (w == 1280) {
            EXPECT_EQ(box.top, 36.0) << "a one-line header";
        } else if (w <= 640) {
            EXPECT_GT(box.top, 36.0 + 14.0) << "more than one line";
        }
    }
}

// The box stays where it is when a later frame's header is longer (the rate appears after frame 0,
// counts grow): no jumping in a movie.
TEST_F(FrameLayout, HeaderLinesDoNotChangeFromFrameToFrame) {
    Renderer renderer(sized(640, 480));
    Image image;
    Snapshot s = testing::fixed_state();
    FrameInfo first = busy_info();
    first.collision_frequency = -1;
    renderer.render(s, first, testing::fixed_panels(24.0), image);
    const double top = renderer.box_layout().top;
    s.time = 98765.43;
    s.counters.collisions = 1234567890;
    renderer.render(s, busy_info(), testing::fixed_panels(24.0), image);
    EXPECT_EQ(renderer.box_layout().top, top);
}

TEST(WrapItems, FillsLinesGreedilyAndGivesAWideItemALineOfItsOwn) {
    EXPECT_EQ(wrap_items({10, 10, 10}, 2, 40), (std::vector<int>{0, 0, 0}));
    EXPECT_EQ(wrap_items({10, 10, 10}, 2, 30), (std::vector<int>{0, 0, 1}));
    EXPECT_EQ(wrap_items({50, 10, 10}, 2, 30), (std::vector<int>{0, 1, 1}));
    EXPECT_EQ(wrap_items({}, 2, 30), (std::vector<int>{}));
}

TEST(WrapWords, JoinsWordsIntoLinesThatFit) {
    auto chars = [](const std::string& s) { return static_cast<float>(s.size()); };
    EXPECT_EQ(wrap_words("T, Tx, Ty", 6, chars), (std::vector<std::string>{"T, Tx,", "Ty"}));
    EXPECT_EQ(wrap_words("T, Tx, Ty", 9, chars), (std::vector<std::string>{"T, Tx, Ty"}));
    EXPECT_EQ(wrap_words("eta/eta0", 3, chars), (std::vector<std::string>{"eta/eta0"}));
}

// At 560 px the profile panels are narrower than "T, Tx, Ty", which was cut to its middle: it now
// wraps onto a second line below the panel, and no x label or tick label leaves its column (the
// panel and half the gap to each neighbour) into the next panel's.
TEST_F(FrameLayout, ProfileAxisLabelsWrapInsideTheirColumnInNarrowFrames) {
    const int W = 560;
    Renderer renderer(sized(W, 420));
    Image image;
    renderer.render(testing::fixed_state(), busy_info(), testing::fixed_panels(24.0), image);
    const BoxLayout& box = renderer.box_layout();
    const int by1 = static_cast<int>(box.top + box.height_px());
    // The panel frames: ink columns along a row in the middle of the box height, right of the box.
    const int mid = static_cast<int>(box.top + 0.5 * box.height_px());
    std::vector<int> edges;
    for (int x = static_cast<int>(box.left + box.width_px()) + 90; x < W; ++x) {
        if (is_ink(image.at(x, mid)) && (edges.empty() || x > edges.back() + 1)) edges.push_back(x);
    }
    if (edges.size() != 6u) write_png(std::string(VIBROGAS_TEST_OUTPUT_DIR) + "/labels_560.png", image);
    ASSERT_EQ(edges.size(), 6u) << "three profile panels (the distributions go below)";
    // Rows of the x label's first and second line (13 px font, 6 px below the tick labels).
    auto ink_columns = [&](int y0, int y1, int x0, int x1) {
        std::vector<int> cols;
        for (int x = x0; x < x1; ++x) {
            for (int y = y0; y < y1; ++y) {
                if (inky(image.at(x, y))) {
                    cols.push_back(x);
                    break;
                }
            }
        }
        return cols;
    };
    const int line1 = by1 + 6 + 13, line2 = line1 + 13;
    // "T, Tx, Ty" is the second panel's label: its second line, "Ty", is there.
    EXPECT_FALSE(ink_columns(line2, line2 + 13, edges[2], edges[3]).empty()) << "the label's second line";
    // Each panel's labels (ticks and x label) lie in its column: nothing crosses the middle of
    // the gap between two panels, nor the frame's right edge.
    for (std::size_t k = 1; k < 3; ++k) {
        const int gap_middle = (edges[2 * k - 1] + edges[2 * k]) / 2;
        EXPECT_TRUE(ink_columns(by1 + 5, line2 + 13, gap_middle, gap_middle + 1).empty()) << "gap " << k;
    }
    EXPECT_TRUE(ink_columns(by1 + 5, line2 + 13, W - 1, W).empty());
}

// The profiles' grid lines are the box's height ticks (the box's y axis continued across the
// plots): the plot picked its own ticks, at a different step (every 10 beside box ticks every 20).
TEST_F(FrameLayout, ProfileGridLinesContinueTheBoxHeightTicks) {
    for (const auto& [w, h] : {std::pair{800, 450}, {640, 480}, {1280, 720}}) {
        SCOPED_TRACE(std::to_string(w) + "x" + std::to_string(h));
        Snapshot s = testing::fixed_state();
        s.lx = s.ly = 99;
        s.bottom = s.top = WallKind::Sinusoidal;
        s.wall_reach[0] = s.wall_reach[1] = 10;
        s.wall_y[0] = 0;
        s.wall_y[1] = 99;
        Renderer renderer(sized(w, h));
        Image image;
        // One profile with its points at x = 0.1: the panel's right part is grid only.
        renderer.render(s, {}, one_profile({0.1, 0.1}, {20, 80}), image);
        const BoxLayout& box = renderer.box_layout();
        // The box's tick marks: ink at 10 px left of the box.
        std::vector<int> ticks, grid;
        const int tick_x = static_cast<int>(box.left) - 10;
        for (int y = 0; y < h; ++y) {
            if (inky(image.at(tick_x, y))) ticks.push_back(y);
        }
        // The panel's right edge, then a column at 90% of its width (between the x grid lines).
        const int mid = static_cast<int>(box.top + 0.5 * box.height_px());
        int x1 = w - 1;
        while (x1 > 0 && !inky(image.at(x1, mid))) --x1;
        const int column = x1 - 10;
        for (int y = static_cast<int>(box.top) + 2; y < static_cast<int>(box.top + box.height_px()) - 1;
             ++y) {
            if (is_grid(image.at(column, y))) grid.push_back(y);
        }
        ASSERT_GE(ticks.size(), 3u);
        // The box's end ticks may sit on the panel's frame; the ones inside are grid lines, and no others.
        std::vector<int> inner;
        for (int t : ticks) {
            if (t > box.top + 1 && t < box.top + box.height_px() - 1) inner.push_back(t);
        }
        EXPECT_EQ(grid, inner);
    }
}

// A profile line broken by empty slices (NaN) around every point drew nothing at all.
TEST_F(FrameLayout, IsolatedProfilePointsAreDrawnAsDots) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const std::uint32_t magenta = 0xff00ff;  // a colour nothing else in the frame has
    Renderer renderer(sized(800, 450));
    Image image;
    const PlotPanels panels =
        one_profile({nan, 0.5, nan, 0.3, nan, 0.7, nan}, {1, 4, 8, 12, 16, 20, 23}, true, magenta);
    renderer.render(testing::fixed_state(), {}, panels, image);
    int dot_pixels = 0;
    for (int y = 0; y < image.height; ++y) {
        for (int x = 0; x < image.width; ++x) {
            const std::uint8_t* p = image.at(x, y);
            if (p[0] > 200 && p[1] < 60 && p[2] > 200) ++dot_pixels;
        }
    }
    EXPECT_GE(dot_pixels, 3 * 4) << "three dots of a few pixels each";
}

}  // namespace
}  // namespace vg::render

namespace vg::render {
namespace {

// Issue 14: P_yy's measured (solid) and EOS (dashed) lines were explained nowhere: a panel too
// narrow for a legend inside dropped it. Every panel drawn with two or more labelled series now has
// a legend (inside, or under its x label), at every frame size with plots.
TEST_F(FrameLayout, EveryPanelWithTwoOrMoreSeriesHasALegend) {
    const Snapshot s = testing::fixed_state();
    PlotPanels panels = testing::fixed_panels(s.ly);
    PlotData pyy{"", {"P_yy", AxisScale::Linear, {}, {}}, {"y", AxisScale::Linear, {}, {}}, {}};
    Series measured, eos;
    measured.label = "meas.";
    eos.label = "EOS";
    eos.dashed = true;
    for (int k = 0; k < 24; ++k) {
        const double y = (k + 0.5) * s.ly / 24.0;
        measured.x.push_back(0.095 + 0.001 * std::sin(y));
        eos.x.push_back(0.094);
        measured.y.push_back(y);
        eos.y.push_back(y);
    }
    pyy.series = {measured, eos};
    panels.profiles.push_back(pyy);
    auto labelled = [](const PlotData& p) {
        return std::count_if(p.series.begin(), p.series.end(),
                             [](const Series& x) { return !x.label.empty(); });
    };
    for (auto [w, h] : {std::pair{1280, 720}, {640, 480}, {480, 800}, {1920, 1080}}) {
        RendererOptions o;
        o.width = w;
        o.height = h;
        Renderer renderer(o);
        Image image;
        renderer.render(s, FrameInfo{}, panels, image);
        ASSERT_EQ(renderer.profiles_drawn().size(), panels.profiles.size()) << w << "x" << h;
        for (std::size_t k = 0; k < renderer.profiles_drawn().size(); ++k) {
            if (labelled(panels.profiles[k]) < 2) continue;
            EXPECT_GE(renderer.profiles_drawn()[k].legend_entries, 2)
                << "profile " << k << " at " << w << "x" << h;
        }
        for (std::size_t k = 0; k < renderer.others_drawn().size(); ++k) {
            if (labelled(panels.others[k]) < 2) continue;
            EXPECT_GE(renderer.others_drawn()[k].legend_entries, 2)
                << "other " << k << " at " << w << "x" << h;
        }
    }
}

// At 8192 px the text stayed 13 px (a speck in the picture) and the box's height ticks came every
// 0.5 sigma. Drawn at 8192x4608, the header's letters are about six times as tall as at 1280 px,
// the box has as many height ticks as there, and every panel is drawn with its legend.
TEST_F(FrameLayout, At8192PxTextAndTicksAreScaledWithTheFrame) {
    const Snapshot s = testing::fixed_state();
    const PlotPanels panels = testing::fixed_panels(s.ly);
    auto ink_rows_of_header = [](const Image& image, const BoxLayout& box) {
        int first = -1, last = -1;
        for (int y = 0; y < static_cast<int>(box.top - box.wall_px); ++y) {
            for (int x = 0; x < image.width / 4; ++x) {
                if (inky(image.at(x, y))) {
                    if (first < 0) first = y;
                    last = y;
                    break;
                }
            }
        }
        return last - first + 1;  // from the first line's top to the last line's bottom
    };
    Image small, big;
    Renderer r1(sized(1280, 720));
    r1.render(s, busy_info(), panels, small);
    Renderer r6(sized(8192, 4608));
    r6.render(s, busy_info(), panels, big);
    EXPECT_EQ(r6.frame_layout().font_px, 78.0f);
    EXPECT_EQ(r6.frame_layout().ui_scale, 6.0f);
    const int h1 = ink_rows_of_header(small, r1.box_layout()), h6 = ink_rows_of_header(big, r6.box_layout());
    EXPECT_NEAR(static_cast<double>(h6) / h1, 6.0, 0.6) << h1 << " and " << h6 << " rows";
    // Height ticks: the tick marks are ink in the column 10 px (60 px at scale 6) left of the box.
    auto tick_marks = [](const Image& image, const BoxLayout& box, int dx) {
        int marks = 0;
        bool in = false;
        const int x = static_cast<int>(box.left) - dx;
        for (int y = static_cast<int>(box.top); y <= static_cast<int>(box.top + box.height_px()); ++y) {
            const bool ink = inky(image.at(x, y));
            if (ink && !in) ++marks;
            in = ink;
        }
        return marks;
    };
    const int m1 = tick_marks(small, r1.box_layout(), 10), m6 = tick_marks(big, r6.box_layout(), 60);
    EXPECT_GE(m1, 3);
    EXPECT_NEAR(m6, m1, 2) << "about as many ticks as at 1280 px, not one every 0.5 sigma";
    // Lines follow the ui scale too: a panel's frame and a disk's outline are about six times as
    // wide (they stayed 1 px, hairlines in an 8192 px picture).
    auto frame_width = [](const Image& image, const PixelRect& r) {
        const int y = static_cast<int>(0.5f * (r.y0 + r.y1));
        int n = 0;
        for (int x = static_cast<int>(r.x0) - 12; x <= static_cast<int>(r.x0) + 12; ++x)
            n += is_ink(image.at(x, y));
        return n;
    };
    auto outline_width = [&](const Image& image, const BoxLayout& box) {
        // Along a ray right from disk 0's centre: the darker rim pixels before the background.
        const int cx = static_cast<int>(box.pixel_x(s.position[0].x)),
                  cy = static_cast<int>(box.pixel_row(s.position[0].y));
        const std::uint8_t* fill = image.at(cx, cy);
        const int fill_sum = fill[0] + fill[1] + fill[2];
        int n = 0;
        for (int x = cx; x < cx + static_cast<int>(box.scale); ++x) {
            const std::uint8_t* p = image.at(x, cy);
            n += p[0] + p[1] + p[2] < 0.7 * fill_sum;
        }
        return n;
    };
    const int f1 = frame_width(small, r1.frame_layout().profiles[0]),
              f6 = frame_width(big, r6.frame_layout().profiles[0]);
    EXPECT_GE(f1, 1);
    EXPECT_NEAR(static_cast<double>(f6) / f1, 6.0, 1.5) << f1 << " and " << f6 << " px";
    const int o1 = outline_width(small, r1.box_layout()), o6 = outline_width(big, r6.box_layout());
    EXPECT_GE(o1, 1);
    EXPECT_GE(o6, 4 * o1) << o1 << " and " << o6 << " px";
    ASSERT_EQ(r6.profiles_drawn().size(), panels.profiles.size());
    ASSERT_EQ(r6.others_drawn().size(), panels.others.size());
    EXPECT_GE(r6.profiles_drawn()[1].legend_entries, 3) << "T, Tx, Ty";
    EXPECT_GE(r6.others_drawn()[0].legend_entries, 2);
}

// Issue 14: each plot panel states what it averages over ("t = 2000..2030, 300 samples"): on the
// profiles' title row or under the group, and under the distribution column, at every size with
// room for plots. The long "final profiles of run DIR, ..." had no room at 1280x720 and 1024x768:
// its path is shortened from the left and rows are kept for it above the panels.
TEST_F(FrameLayout, EveryPanelSaysWhatItAveragesOver) {
    const Snapshot s = testing::fixed_state();
    for (const std::string span :
         {"t = 2000..2030, 300 samples",
          "final profiles of run /home/physicist/runs/alpha-0.9/default, t = 1005..41005, 160000 samples"}) {
        PlotPanels panels = testing::fixed_panels(s.ly);
        for (auto* list : {&panels.profiles, &panels.others})
            for (PlotData& p : *list) p.span = span;
        for (auto [w, h] : {std::pair{1280, 720}, {1920, 1080}, {1024, 768}}) {
            Renderer renderer(sized(w, h));
            Image image;
            renderer.render(s, FrameInfo{}, panels, image);
            ASSERT_FALSE(renderer.profiles_drawn().empty()) << w << "x" << h;
            ASSERT_FALSE(renderer.others_drawn().empty()) << w << "x" << h;
            for (const PlotDrawn& d : renderer.profiles_drawn())
                EXPECT_TRUE(d.span_shown) << "a profile panel at " << w << "x" << h << ": " << span;
            for (const PlotDrawn& d : renderer.others_drawn())
                EXPECT_TRUE(d.span_shown) << "a distribution panel at " << w << "x" << h << ": " << span;
        }
    }
}

}  // namespace
}  // namespace vg::render
