#include "render/output/png_sink.hpp"

#include <cstdio>

#include "render/output/png_io.hpp"

namespace vg::render {

std::string frame_path(const std::string& directory, std::uint64_t index) {
    char name[32];
    std::snprintf(name, sizeof name, "%06llu.png", static_cast<unsigned long long>(index));
    return directory + "/" + name;
}

PngSequenceSink::PngSequenceSink(std::string directory, std::size_t queue_capacity, PngText text)
    : directory_(std::move(directory)),
      text_(std::move(text)),
      worker_(queue_capacity, [this, index = std::uint64_t{0}](const Image& frame) mutable {
          write_png(frame_path(directory_, index++), frame, kFastPngLevel, text_);
      }) {}

}  // namespace vg::render
