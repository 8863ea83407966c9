// Orientation and scale: a disk placed at a known box position lands on the expected pixels, with
// y pointing up (the bottom wall at the bottom of the picture) and one box unit = scale pixels.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "render/draw/renderer.hpp"
#include "tests/support/context_test.hpp"

namespace vg::render {
namespace {

using testing::is_colour;

// A 20 x 10 box between elastic walls holding disks of `species` at rest at `positions`.
Snapshot resting_disks(std::vector<SpeciesInfo> species, std::vector<Vec2> positions,
                       std::vector<std::uint32_t> species_of) {
    Snapshot s;
    s.lx = 20;
    s.ly = 10;
    s.bottom = s.top = WallKind::Elastic;
    s.species = std::move(species);
    s.velocity.assign(positions.size(), Vec2{0, 0});
    s.omega.assign(positions.size(), 0.0);
    s.position = std::move(positions);
    s.species_of = std::move(species_of);
    return s;
}

// The box alone (no header, colour bar or plots) in a 640 x 400 frame; returns where it was drawn.
BoxLayout render_box_only(const Snapshot& s, Image& image) {
    RendererOptions o;
    o.width = 640;
    o.height = 400;
    o.header = false;
    o.colour_bar = false;
    Renderer renderer(o);
    renderer.render(s, {}, {}, image);
    return renderer.box_layout();
}

class Orientation : public testing::ContextTest {};

TEST_F(Orientation, DiskAtKnownPositionLandsOnExpectedPixelsWithYUp) {
    // Species a low left, species b high right.
    const Snapshot s = resting_disks({SpeciesInfo{"a", 1, 4.0, 0.5}, SpeciesInfo{"b", 1, 2.0, 0.5}},
                                     {{5.0, 2.5}, {15.0, 7.5}}, {0, 1});
    Image image;
    const BoxLayout box = render_box_only(s, image);
    ASSERT_GT(box.scale, 10.0);
    const Rgba8 a = colourmap(ColourmapId::Tab10).category(0);
    const Rgba8 b = colourmap(ColourmapId::Tab10).category(1);

    // Centre of disk a: column left + 5 s, row top + (ly - 2.5) s, i.e. in the lower half.
    const auto ax = static_cast<int>(std::floor(box.pixel_x(5.0)));
    const auto ay = static_cast<int>(std::floor(box.pixel_row(2.5)));
    EXPECT_GT(ay, static_cast<int>(box.pixel_row(s.ly / 2)));
    EXPECT_TRUE(is_colour(image.at(ax, ay), a));
    const auto bx = static_cast<int>(std::floor(box.pixel_x(15.0)));
    const auto by = static_cast<int>(std::floor(box.pixel_row(7.5)));
    EXPECT_LT(by, static_cast<int>(box.pixel_row(s.ly / 2)));
    EXPECT_TRUE(is_colour(image.at(bx, by), b));
    // Nothing of a at b's mirror position (y flipped): catches an upside-down picture.
    EXPECT_FALSE(is_colour(image.at(ax, static_cast<int>(box.pixel_row(7.5))), a));

    // Scale: the run of disk a's colour through its centre row is its diameter, 4 s pixels (+-2:
    // the dark rim and the anti-aliased edge).
    int run = 0;
    for (int x = 0; x < image.width; ++x)
        run += (std::abs(image.at(x, ay)[2] - a.b) <= 60 && std::abs(image.at(x, ay)[0] - a.r) <= 60) ? 1 : 0;
    EXPECT_NEAR(run, 4.0 * box.scale, 3.0);
    // Just outside the rim, 2.1 + 0.1 units right of the centre: box background.
    const auto outside = static_cast<int>(std::round(box.pixel_x(5.0 + 2.2)));
    EXPECT_GT(image.at(outside, ay)[0], 230);
    EXPECT_GT(image.at(outside, ay)[2], 230);
    // The box spans scale * lx pixels.
    EXPECT_NEAR(box.width_px(), 20 * box.scale, 1e-9);
}

TEST_F(Orientation, PeriodicImageAppearsAcrossTheRightEdge) {
    // Overlaps x = 0: 1.5 units of it show at the right edge.
    const Snapshot s = resting_disks({SpeciesInfo{"a", 1, 4.0, 0.5}}, {{0.5, 5.0}}, {0});
    Image image;
    const BoxLayout box = render_box_only(s, image);
    const Rgba8 a = colourmap(ColourmapId::Tab10).category(0);
    const int row = static_cast<int>(box.pixel_row(5.0));
    EXPECT_TRUE(is_colour(image.at(static_cast<int>(box.pixel_x(19.5)), row), a));
    EXPECT_TRUE(is_colour(image.at(static_cast<int>(box.pixel_x(0.5)), row), a));
    // Not drawn outside the box (left of x = 0).
    EXPECT_FALSE(is_colour(image.at(static_cast<int>(box.pixel_x(0.0)) - 3, row), a));
}

}  // namespace
}  // namespace vg::render
