#include "render/output/gif_palette.hpp"

#include <algorithm>
#include <utility>

namespace vg::render {
namespace {

std::uint32_t rgb_of(const std::uint8_t* p) {
    return (std::uint32_t{p[0]} << 16) | (std::uint32_t{p[1]} << 8) | std::uint32_t{p[2]};
}

}  // namespace

GifPalette::GifPalette(const Image& first) {
    std::unordered_map<std::uint32_t, std::uint64_t> counts;
    for (int y = 0; y < first.height; ++y)
        for (int x = 0; x < first.width; ++x) ++counts[rgb_of(first.at(x, y))];
    std::vector<std::pair<std::uint64_t, std::uint32_t>> by_count;
    by_count.reserve(counts.size());
    for (const auto& [rgb, n] : counts) by_count.emplace_back(n, rgb);
    // Most frequent first; equal counts by colour, so the palette does not depend on hash order.
    std::sort(by_count.begin(), by_count.end(), [](const auto& a, const auto& b) {
        return a.first != b.first ? a.first > b.first : a.second < b.second;
    });
    std::size_t k = 0;
    for (; k < by_count.size() && k < static_cast<std::size_t>(kExactColours); ++k)
        entries_[k] = 0xff000000u | by_count[k].second;
    // The cube (6 reds, 7 greens, 5 blues: the eye is most sensitive to green, least to blue) fills
    // the rest; unused exact slots repeat its first entry (black).
    std::vector<std::uint32_t> cube;
    for (int r = 0; r < 6; ++r)
        for (int g = 0; g < 7; ++g)
            for (int b = 0; b < 5; ++b) {
                cube.push_back(0xff000000u | (static_cast<std::uint32_t>(r * 255 / 5) << 16) |
                               (static_cast<std::uint32_t>(g * 255 / 6) << 8) |
                               static_cast<std::uint32_t>(b * 255 / 4));
            }
    for (std::size_t c = 0; c < cube.size(); ++c)
        entries_[static_cast<std::size_t>(kExactColours) + c] = cube[c];
    for (; k < static_cast<std::size_t>(kExactColours); ++k) entries_[k] = cube.front();
}

std::uint8_t GifPalette::index_of(std::uint32_t rgb) {
    if (const auto it = cache_.find(rgb); it != cache_.end()) return it->second;
    const int r = static_cast<int>((rgb >> 16) & 0xff), g = static_cast<int>((rgb >> 8) & 0xff),
              b = static_cast<int>(rgb & 0xff);
    int best = 0;
    long best_d = -1;
    for (int k = 0; k < 256; ++k) {
        const std::uint32_t e = entries_[static_cast<std::size_t>(k)];
        const int dr = r - static_cast<int>((e >> 16) & 0xff), dg = g - static_cast<int>((e >> 8) & 0xff),
                  db = b - static_cast<int>(e & 0xff);
        const long d = 3L * dr * dr + 4L * dg * dg + 2L * db * db;  // weighted as the eye sees
        if (best_d < 0 || d < best_d) {
            best_d = d;
            best = k;
        }
    }
    if (cache_.size() > (1u << 20)) cache_.clear();  // bounded: a long movie of smooth gradients
    const auto index = static_cast<std::uint8_t>(best);
    cache_.emplace(rgb, index);
    return index;
}

void GifPalette::quantise(const Image& image, std::uint8_t* out, int stride) {
    for (int y = 0; y < image.height; ++y) {
        std::uint8_t* row = out + static_cast<std::ptrdiff_t>(y) * stride;
        std::uint32_t last = 0xffffffffu;  // runs of one colour (most of a frame) skip the lookup
        std::uint8_t last_index = 0;
        for (int x = 0; x < image.width; ++x) {
            const std::uint32_t rgb = rgb_of(image.at(x, y));
            if (rgb != last) {
                last = rgb;
                last_index = index_of(rgb);
            }
            row[x] = last_index;
        }
    }
}

}  // namespace vg::render
