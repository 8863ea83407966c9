#pragma once
// "The same picture", one definition for `vibrogas compare A.png B.png` and the golden tests: two
// images of the same size match when at most `allowed_fraction` of their pixels differ by more than
// `channel_tolerance` in some channel (R, G, B or A, 0..255). The heatmap shows where: a pixel
// beyond the tolerance is red, one within it grey (darker the larger the difference, amplified 8x),
// an equal one white.

#include <cstddef>

#include "render/output/image.hpp"

namespace vg::render {

struct ImageTolerance {
    int channel_tolerance = 2;       // largest difference per channel that still counts as equal
    double allowed_fraction = 1e-3;  // share of pixels allowed beyond it
};

struct ImageDiff {
    std::size_t pixels = 0;     // width * height
    std::size_t differing = 0;  // pixels beyond the channel tolerance
    int worst = 0;              // largest channel difference anywhere
    double fraction = 0.0;      // differing / pixels
    bool matches = false;       // fraction <= allowed_fraction
    Image heatmap;              // same size as the inputs
};

// Throws std::invalid_argument when the sizes differ (saying both) or a tolerance is out of range
// (channel 0..255, fraction 0..1).
ImageDiff compare_images(const Image& a, const Image& b, const ImageTolerance& tolerance = {});

}  // namespace vg::render
