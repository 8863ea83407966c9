#pragma once
// PNG files through libpng. Writing is atomic (temporary name, then rename).

#include <string>
#include <utility>
#include <vector>

#include "render/output/image.hpp"

namespace vg::render {

// zlib level 0..9; 1 is fast and is what frame sequences use (the default level costs more than
// rendering a frame).
inline constexpr int kFastPngLevel = 1;

// PNG text chunks (tEXt): keyword (1-79 Latin-1 characters, e.g. "Title", "vibrogas.seed") and text.
using PngText = std::vector<std::pair<std::string, std::string>>;

// Writes `image` as 8-bit RGBA, with `text` as tEXt chunks before the image data. Throws
// std::runtime_error naming the path on failure (or a keyword libpng refuses).
void write_png(const std::string& path, const Image& image, int compression_level = kFastPngLevel,
               const PngText& text = {});

// Reads an 8-bit RGB or RGBA PNG (converted to RGBA). Throws std::runtime_error naming the path.
Image read_png(const std::string& path);

// The text chunks (tEXt, zTXt, iTXt) of a PNG file, in file order. Throws std::runtime_error.
PngText read_png_text(const std::string& path);

}  // namespace vg::render
