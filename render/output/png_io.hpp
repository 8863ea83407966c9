#pragma once
// PNG files through libpng. Writing is atomic (temporary name, then rename).

#include <string>

#include "render/output/image.hpp"

namespace vg::render {

// zlib level 0..9; 1 is fast and is what frame sequences use (the default level costs more than
// rendering a frame).
inline constexpr int kFastPngLevel = 1;

// Writes `image` as 8-bit RGBA. Throws std::runtime_error naming the path on failure.
void write_png(const std::string& path, const Image& image, int compression_level = kFastPngLevel);

// Reads an 8-bit RGB or RGBA PNG (converted to RGBA). Throws std::runtime_error naming the path.
Image read_png(const std::string& path);

}  // namespace vg::render
