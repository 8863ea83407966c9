#include "render/output/image.hpp"

namespace vg::render {

void Image::resize(int w, int h) {
    width = w;
    height = h;
    rgba.resize(static_cast<std::size_t>(w) * static_cast<std::size_t>(h) * 4);
}

}  // namespace vg::render
