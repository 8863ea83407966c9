// `vibrogas compare A.png B.png`: the one definition of "the same picture" (render/output/image_diff.hpp,
// which the goldens use too) through the command: a frame matches itself, a frame with one disk
// moved differs and the heatmap is red where the disk was and where it went; bad input exits 2.
#include <gtest/gtest.h>

#include <filesystem>
#include <sstream>

#include "app/cli_errors.hpp"
#include "app/compare/compare_command.hpp"
#include "render/draw/renderer.hpp"
#include "render/output/image_diff.hpp"
#include "render/output/png_io.hpp"
#include "tests/support/context_test.hpp"
#include "tests/support/scratch_dir.hpp"

namespace fs = std::filesystem;

namespace vg::render {
namespace {

class CompareImages : public testing::ContextTest {
  protected:
    // The fixed state rendered into dir/name; returns where the box was drawn.
    BoxLayout render_to(const Snapshot& s, const fs::path& path, int width = 480, int height = 300) {
        RendererOptions o;
        o.width = width;
        o.height = height;
        Renderer renderer(o);
        Image image;
        renderer.render(s, FrameInfo{}, {}, image);
        write_png(path.string(), image);
        return renderer.box_layout();
    }
    static int compare(const std::vector<std::string>& inputs, const fs::path& out) {
        app::CompareOptions o;
        o.inputs = inputs;
        o.out = out.string();
        return app::run_compare(o);
    }
};

TEST_F(CompareImages, AFrameMatchesItselfAndOneMovedDiskShowsInTheHeatmap) {
    const fs::path dir = vg::testing::scratch_dir("images");
    Snapshot s = testing::fixed_state();
    const BoxLayout box = render_to(s, dir / "a.png");
    EXPECT_EQ(compare({(dir / "a.png").string(), (dir / "a.png").string()}, dir / "same"), app::kExitOk);
    const Image same = read_png((dir / "same" / "diff.png").string());
    EXPECT_EQ(compare_images(same, same).differing, 0u);

    // Disk 0 moved by a quarter of the box sideways.
    const Vec2 from = s.position[0];
    const Vec2 to{std::fmod(from.x + 0.25 * s.lx, s.lx), from.y};
    s.position[0] = to;
    render_to(s, dir / "b.png");
    EXPECT_EQ(compare({(dir / "a.png").string(), (dir / "b.png").string()}, dir / "moved"),
              app::kExitRunFailed);
    const Image heat = read_png((dir / "moved" / "diff.png").string());
    auto red_at = [&](Vec2 p) {
        const auto* px = heat.at(static_cast<int>(box.pixel_x(p.x)), static_cast<int>(box.pixel_row(p.y)));
        return px[0] == 255 && px[1] == 0 && px[2] == 0;
    };
    EXPECT_TRUE(red_at(from)) << "the disk's old place";
    EXPECT_TRUE(red_at(to)) << "the disk's new place";
    // Red only near the two places: about two disks' worth of pixels, not the frame.
    std::size_t red = 0;
    for (int y = 0; y < heat.height; ++y)
        for (int x = 0; x < heat.width; ++x) red += heat.at(x, y)[0] == 255 && heat.at(x, y)[1] == 0 ? 1 : 0;
    const double disk_px = 3.14159 * 0.25 * s.species[s.species_of[0]].diameter *
                           s.species[s.species_of[0]].diameter * box.scale * box.scale;
    EXPECT_GT(static_cast<double>(red), 1.0 * disk_px);
    EXPECT_LT(static_cast<double>(red), 3.0 * disk_px);
}

TEST_F(CompareImages, ImagesOfDifferentSizesAndMissingFilesAreBadInput) {
    const fs::path dir = vg::testing::scratch_dir("sizes");
    render_to(testing::fixed_state(), dir / "a.png");
    render_to(testing::fixed_state(), dir / "small.png", 240, 150);
    auto message = [&](const std::vector<std::string>& inputs) -> std::string {
        try {
            compare(inputs, dir / "out");
        } catch (const app::UsageError& e) {
            return e.what();
        }
        return "(accepted)";
    };
    EXPECT_NE(message({(dir / "a.png").string(), (dir / "small.png").string()})
                  .find("differ in size: 480x300 and 240x150"),
              std::string::npos);
    EXPECT_NE(message({(dir / "a.png").string(), (dir / "none.png").string()}).find("does not exist"),
              std::string::npos);
    EXPECT_NE(message({(dir / "a.png").string(), (dir / "a.png").string(), (dir / "a.png").string()})
                  .find("exactly two images"),
              std::string::npos);
}

TEST(ImageDiff, TheToleranceIsPerChannelAndTheFractionPerImage) {
    Image a, b;
    a.resize(10, 10);
    b.resize(10, 10);
    b.at(3, 4)[1] = 3;  // one pixel 3 levels off in green
    EXPECT_EQ(compare_images(a, b, {2, 0.0}).differing, 1u);
    EXPECT_FALSE(compare_images(a, b, {2, 0.0}).matches);
    EXPECT_TRUE(compare_images(a, b, {2, 0.01}).matches);  // 1 of 100 pixels allowed
    EXPECT_TRUE(compare_images(a, b, {3, 0.0}).matches);
    EXPECT_EQ(compare_images(a, b).worst, 3);
    const auto* px = compare_images(a, b, {2, 0.0}).heatmap.at(3, 4);
    EXPECT_TRUE(px[0] == 255 && px[1] == 0 && px[2] == 0);
}

}  // namespace
}  // namespace vg::render
