#pragma once
// A UI frame as the bytes a browser shows: JPEG (libjpeg-turbo) for the WebSocket stream, where
// it is several times smaller and faster to make than PNG (README "Browser front-end" has the
// numbers), and PNG (libpng) for GET /frame.png, where every pixel counts.

#include <string>

#include "render/output/image.hpp"

namespace vg::app::explore {

// quality 1..100; 4:2:0 chroma, fast DCT.
std::string encode_jpeg(const render::Image& image, int quality);

// zlib level 0..9.
std::string encode_png(const render::Image& image, int level);

}  // namespace vg::app::explore
