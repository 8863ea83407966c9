#include "render/output/image_diff.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <stdexcept>
#include <string>

namespace vg::render {

ImageDiff compare_images(const Image& a, const Image& b, const ImageTolerance& tol) {
    if (a.width != b.width || a.height != b.height) {
        throw std::invalid_argument("the images differ in size: " + std::to_string(a.width) + "x" +
                                    std::to_string(a.height) + " and " + std::to_string(b.width) + "x" +
                                    std::to_string(b.height));
    }
    if (tol.channel_tolerance < 0 || tol.channel_tolerance > 255)
        throw std::invalid_argument("the channel tolerance must be 0..255, got " +
                                    std::to_string(tol.channel_tolerance));
    if (!(tol.allowed_fraction >= 0.0 && tol.allowed_fraction <= 1.0))
        throw std::invalid_argument("the allowed fraction of differing pixels must be 0..1, got " +
                                    std::to_string(tol.allowed_fraction));
    ImageDiff d;
    d.heatmap.resize(a.width, a.height);
    for (int y = 0; y < a.height; ++y) {
        for (int x = 0; x < a.width; ++x) {
            int diff = 0;
            for (int c = 0; c < 4; ++c)
                diff = std::max(diff, std::abs(int{a.at(x, y)[c]} - int{b.at(x, y)[c]}));
            d.worst = std::max(d.worst, diff);
            const bool over = diff > tol.channel_tolerance;
            d.differing += over ? 1 : 0;
            const auto grey = static_cast<std::uint8_t>(255 - std::min(255, diff * 8));
            std::uint8_t* out = d.heatmap.at(x, y);
            out[0] = over ? 255 : grey;
            out[1] = over ? 0 : grey;
            out[2] = over ? 0 : grey;
            out[3] = 255;
        }
    }
    d.pixels = static_cast<std::size_t>(a.width) * static_cast<std::size_t>(a.height);
    d.fraction = d.pixels > 0 ? static_cast<double>(d.differing) / static_cast<double>(d.pixels) : 0.0;
    d.matches = d.fraction <= tol.allowed_fraction;
    return d;
}

}  // namespace vg::render
