#pragma once
// The checksum of one trajectory frame, stored in /parameters/vibrogas/frame_checksum: FNV-1a's
// step taken on 64-bit words (h = (h ^ w) * prime) over the bytes of its positions, velocities,
// spins, walls, collision count, time and step, in that order (a tail shorter than a word is
// zero-padded).
//
// Why not HDF5's Fletcher-32 filter: a file cut short reads as zeros past its end, and Fletcher-32
// of zeros is zero, so a lost chunk passes it. Here h starts odd and every step multiplies by an
// odd prime, so no run of zeros hashes to zero. Word-wise, it costs ~1 ns per 8 bytes.

#include <cstddef>
#include <cstdint>
#include <cstring>

namespace vg::app {

class FrameChecksum {
  public:
    void add(const void* data, std::size_t bytes) {
        const auto* p = static_cast<const unsigned char*>(data);
        std::size_t i = 0;
        for (; i + 8 <= bytes; i += 8) {
            std::uint64_t w;
            std::memcpy(&w, p + i, 8);
            step(w);
        }
        if (i < bytes) {
            std::uint64_t w = 0;
            std::memcpy(&w, p + i, bytes - i);
            step(w);
        }
    }
    std::uint64_t value() const { return hash_; }

  private:
    void step(std::uint64_t w) { hash_ = (hash_ ^ w) * 0x100000001b3ULL; }
    std::uint64_t hash_ = 0xcbf29ce484222325ULL;
};

}  // namespace vg::app
