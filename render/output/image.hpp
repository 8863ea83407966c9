#pragma once
// A picture in main memory: 8-bit RGBA, row 0 at the top (the PNG and video convention).

#include <cstdint>
#include <vector>

namespace vg::render {

struct Image {
    int width = 0;
    int height = 0;
    std::vector<std::uint8_t> rgba;  // width * height * 4 bytes, row-major, top row first

    void resize(int w, int h);
    // Pixel (x, y) with y counted from the top; no bounds check.
    const std::uint8_t* at(int x, int y) const {
        return rgba.data() + (static_cast<std::size_t>(y) * width + x) * 4;
    }
    std::uint8_t* at(int x, int y) { return rgba.data() + (static_cast<std::size_t>(y) * width + x) * 4; }
};

}  // namespace vg::render
