#pragma once
// One 256-colour palette for a whole GIF, and frames quantised to it. FFmpeg's GIF encoder, given
// RGB8 (3-3-2 bit) frames, drew every pixel that changed from the second frame on in yellow (its
// transparency index for unchanged pixels landed on a colour in use). Quantising ourselves to one
// palette (PAL8) makes the encoder's frame differences those of the quantised frames, and a pixel
// that does not change keeps its index, so static parts of frame k decode exactly as in frame 0.
//
// The palette: the most frequent exact colours of the first frame (the box background, ink, the
// colour bar and species colours, panel frames: what a frame of this renderer is mostly made of),
// then a 6x7x5 colour cube for everything else (disks coloured by a quantity, anti-aliased edges).

#include <array>
#include <cstdint>
#include <unordered_map>
#include <vector>

#include "render/output/image.hpp"

namespace vg::render {

class GifPalette {
  public:
    static constexpr int kExactColours = 46;  // 256 - 6 * 7 * 5

    // From the frame the movie starts with.
    explicit GifPalette(const Image& first);

    // 0xAARRGGBB entries (alpha 255), FFmpeg's PAL8 palette layout.
    const std::array<std::uint32_t, 256>& entries() const { return entries_; }

    // Palette index of each pixel (row-major, `stride` bytes per output row): exact colours of the
    // palette map to themselves, others to the nearest entry (squared RGB distance).
    void quantise(const Image& image, std::uint8_t* out, int stride);

    // Nearest entry of one colour (0xRRGGBB).
    std::uint8_t index_of(std::uint32_t rgb);

  private:
    std::array<std::uint32_t, 256> entries_{};
    std::unordered_map<std::uint32_t, std::uint8_t> cache_;  // colour -> index, across frames
};

}  // namespace vg::render
