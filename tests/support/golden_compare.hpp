#pragma once
// Golden-image comparison for the explorer's frames, with the tolerance and conventions of
// tests/render/golden_test.cpp: a pixel matches when every channel differs by at most 2; an image
// when at most 0.1% of its pixels do not. VIBROGAS_UPDATE_GOLDENS=1 rewrites tests/golden/explore/.
// On failure the frame and a diff image go to the test output folder.

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "render/output/image.hpp"
#include "render/output/png_io.hpp"

namespace vg::testing {

inline bool regenerating_goldens() {
    const char* v = std::getenv("VIBROGAS_UPDATE_GOLDENS");
    return v != nullptr && std::string(v) == "1";
}

inline void expect_golden(const std::string& name, const render::Image& image) {
    const std::string golden = std::string(VIBROGAS_GOLDEN_DIR) + "/explore/" + name + ".png";
    if (regenerating_goldens()) {
        render::write_png(golden, image, 9);
        return;
    }
    ASSERT_TRUE(std::filesystem::exists(golden))
        << golden << " is missing: run the explore tests with VIBROGAS_UPDATE_GOLDENS=1 to create it";
    const render::Image expected = render::read_png(golden);
    ASSERT_EQ(expected.width, image.width);
    ASSERT_EQ(expected.height, image.height);
    render::Image diff;
    diff.resize(image.width, image.height);
    std::size_t bad = 0;
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x) {
            int d = 0;
            for (int c = 0; c < 4; ++c)
                d = std::max(d, std::abs(int{image.at(x, y)[c]} - int{expected.at(x, y)[c]}));
            const bool over = d > 2;
            bad += over ? 1 : 0;
            std::uint8_t* out = diff.at(x, y);
            const auto grey = static_cast<std::uint8_t>(255 - std::min(255, d * 8));
            out[0] = over ? 255 : grey;
            out[1] = over ? 0 : grey;
            out[2] = over ? 0 : grey;
            out[3] = 255;
        }
    const double fraction = static_cast<double>(bad) / (static_cast<double>(image.width) * image.height);
    if (fraction > 0.001) {
        const std::string out = std::string(VIBROGAS_TEST_OUTPUT_DIR) + "/explore_" + name;
        render::write_png(out + ".actual.png", image);
        render::write_png(out + ".diff.png", diff);
        ADD_FAILURE() << name << ": " << bad << " pixels (" << 100 * fraction
                      << "%) differ by more than 2; see " << out << ".actual.png and " << out << ".diff.png";
    }
}

}  // namespace vg::testing
