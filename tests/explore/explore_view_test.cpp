// Zoom, pan and the colourmap of the explorer's box, from the script (zoom, pan, view reset,
// colormap) and from the mouse through ImGui (the wheel zooms about the point under the pointer,
// a drag moves the view, and neither selects a disk); a golden of a zoomed, magma-coloured view.
#include <cmath>

#include "tests/support/explore_fixture.hpp"
#include "tests/support/golden_compare.hpp"

namespace vg::app::explore {
namespace {

using vg::testing::expect_golden;
using vg::testing::ExploreTest;
using vg::testing::kMixture;
using vg::testing::kSmallGas;

// The box point drawn at frame pixel (px, py).
Vec2 box_point(const render::BoxLayout& v, double px, double py) {
    return {(px - v.left) / v.scale, v.y_max - (py - v.top) / v.scale};
}

TEST_F(ExploreTest, ZoomFromTheScriptShowsPartOfTheBoxAtThatScaleAndViewResetTheWhole) {
    auto e = open();
    play(*e, "run 6\ncolor speed\ncolormap magma\nzoom 4 20 30\nscreenshot zoomed");
    EXPECT_EQ(e->value("zoom"), "4");
    EXPECT_EQ(e->value("view.x"), "20");
    EXPECT_EQ(e->value("colormap"), "magma");
    const render::BoxLayout& frame = e->renderer().box_layout();
    const render::BoxLayout& view = e->renderer().view_layout();
    EXPECT_DOUBLE_EQ(view.scale, 4.0 * frame.scale);
    // The view's centre is drawn at the centre of the box's frame.
    const Vec2 c = box_point(view, frame.left + 0.5 * frame.width_px(), frame.top + 0.5 * frame.height_px());
    EXPECT_NEAR(c.x, 20.0, 1e-9);
    EXPECT_NEAR(c.y, 30.0, 1e-9);
    expect_golden("zoom_magma", e->image());
    // A pan beyond the edge stops with the view inside the box.
    play(*e, "pan -100 0");
    EXPECT_NEAR(std::stod(*e->value("view.x")), 0.5 * frame.lx / 4.0, 1e-9);
    play(*e, "view reset\nscreenshot whole");
    EXPECT_EQ(e->value("zoom"), "1");
    EXPECT_DOUBLE_EQ(e->renderer().view_layout().scale, e->renderer().box_layout().scale);
}

TEST_F(ExploreTest, TheWheelZoomsAboutThePointerAndADragPansWithoutSelecting) {
    auto e = open();
    play(*e, "run 4\npause");
    const render::BoxLayout frame = e->renderer().box_layout();
    // Whole pixels: ImGui floors the pointer's position.
    const float px = std::floor(static_cast<float>(frame.left + 0.3 * frame.width_px())),
                py = std::floor(static_cast<float>(frame.top + 0.6 * frame.height_px()));
    const Vec2 before = box_point(e->renderer().view_layout(), px, py);
    e->queue_input({px, py, false, -1, 0.0f});
    e->queue_input({px, py, false, -1, 2.0f});  // two notches away from the user: 1.25^2
    e->queue_input({px, py, false, -1, 0.0f});
    e->settle();
    EXPECT_NEAR(std::stod(*e->value("zoom")), 1.5625, 1e-12);
    const Vec2 after = box_point(e->renderer().view_layout(), px, py);
    EXPECT_NEAR(after.x, before.x, 1e-6);  // the point under the pointer stayed under it
    EXPECT_NEAR(after.y, before.y, 1e-6);

    const double x0 = std::stod(*e->value("view.x")), y0 = std::stod(*e->value("view.y"));
    const double scale = e->renderer().view_layout().scale;
    e->queue_input({px, py, true, -1, 0.0f});
    for (float k = 1; k <= 4; ++k) e->queue_input({px + 10.0f * k, py + 5.0f * k, true, -1, 0.0f});
    e->queue_input({px + 40.0f, py + 20.0f, false, -1, 0.0f});
    e->settle();
    // Dragged 40 px right and 20 px down: the view's centre moved 40 px left and 20 px up (the
    // first 3 px wait for ImGui's drag threshold).
    EXPECT_LT(std::stod(*e->value("view.x")), x0 - 20.0 / scale);
    EXPECT_GT(std::stod(*e->value("view.y")), y0 + 10.0 / scale);
    EXPECT_EQ(e->value("selected"), "none");
}

TEST_F(ExploreTest, TheColourmapChangesTheDisksColoursAndBadNamesAreRefused) {
    auto a = open(), b = open();
    play(*a, "run 4\ncolor vx\nscreenshot a");
    play(*b, "run 4\ncolor vx\ncolormap viridis\nscreenshot b");
    const render::BoxLayout& box = a->renderer().box_layout();
    std::size_t differ = 0;
    for (int y = static_cast<int>(box.top); y < static_cast<int>(box.top + box.height_px()); ++y)
        for (int x = static_cast<int>(box.left); x < static_cast<int>(box.left + box.width_px()); ++x)
            differ += a->image().at(x, y)[0] != b->image().at(x, y)[0] ? 1 : 0;
    EXPECT_GT(differ, 200u);  // every disk changed colour (coolwarm -> viridis)
    EXPECT_THROW(play(*a, "colormap jet"), ActionError);
    EXPECT_THROW(play(*a, "colormap tab10"), ActionError);  // the species palette only
    EXPECT_THROW(play(*a, "zoom 0.5"), ActionError);
    EXPECT_THROW(play(*a, "view all"), ActionError);
    play(*b, "colormap auto");
    EXPECT_EQ(b->value("colormap"), "auto");
}

// Issue 14: species-temperature colours one species (the lightest unless chosen); render has
// --color-species, the explorer the script's `color-species NAME|NUMBER|auto` (and the panel's
// "species" combo, which emits it). The choice reaches the renderer and is shown as color_species.
TEST_F(ExploreTest, ColorSpeciesChoosesTheSpeciesOfSpeciesTemperature) {
    auto e = open(kMixture);
    play(*e, "run 2\ncolor species-temperature\nscreenshot lightest");
    EXPECT_EQ(e->value("color_species"), "auto");
    EXPECT_FALSE(e->renderer().options().colour_species.has_value());
    const std::string lightest = e->renderer().colour_scale().note;
    play(*e, "color-species big\nscreenshot big");
    EXPECT_EQ(e->value("color_species"), "big");
    ASSERT_TRUE(e->renderer().options().colour_species.has_value());
    EXPECT_EQ(*e->renderer().options().colour_species, 1u);
    EXPECT_NE(e->renderer().colour_scale().note, lightest) << "the note names the species coloured";
    play(*e, "colour-species 1");
    EXPECT_EQ(e->value("color_species"), "small");
    EXPECT_THROW(play(*e, "color-species medium"), ActionError);
    EXPECT_THROW(play(*e, "color-species 3"), ActionError);
    play(*e, "color-species auto");
    EXPECT_EQ(e->value("color_species"), "auto");
}

}  // namespace
}  // namespace vg::app::explore
