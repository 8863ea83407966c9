#pragma once
// The checksum of one trajectory frame, stored in /parameters/vibrogas/frame_checksum, over the
// bytes of its positions, velocities, spins (when stored), walls, collision count, time and step,
// in that order, as stored in the file (float32 or float64). The bytes are read as 64-bit
// little-endian words, each add()'s tail shorter than a word zero-padded; each word takes FNV-1a's
// step h = (h ^ w) * prime, h starting at FNV's offset basis.
//
//   format 1: one chain: the checksum is h after the last word.
//   format 2: four lanes: word k (counted over the whole frame) goes to lane k mod 4, each its own
//             chain from the offset basis; the checksum is FNV-1a's step taken on the four lanes'
//             values in lane order, from the offset basis.
//
// Why lanes: one chain is a serial multiply (~4 cycles a word: 3.2 us a frame of 40 bytes a disk at
// N = 500); four independent chains run side by side in the CPU (README "Trajectories", Cost).
// Changing a word changes its lane's value (for fixed other words, each step is a bijection of h),
// so any one damaged word is caught, as with one chain.
//
// Why not HDF5's Fletcher-32 filter: a file cut short reads as zeros past its end, and Fletcher-32
// of zeros is zero, so a lost chunk passes it. Here h starts odd and every step on a zero word
// multiplies by an odd prime, so no run of zeros hashes to zero.

#include <cstddef>
#include <cstdint>
#include <cstring>

namespace vg::app {

class FrameChecksum {
  public:
    // `format`: the trajectory's +format (1: one chain; 2 and later: four lanes).
    explicit FrameChecksum(int format) : lanes_(format <= 1 ? 1 : 4) {}

    void add(const void* data, std::size_t bytes) {
        const auto* p = static_cast<const unsigned char*>(data);
        std::size_t i = 0;
        if (lanes_ == 4) {
            while (next_ != 0 && i + 8 <= bytes) i += step(word(p + i));
            // Four words at a time into four registers: independent multiply chains.
            std::uint64_t h0 = hash_[0], h1 = hash_[1], h2 = hash_[2], h3 = hash_[3];
            for (; i + 32 <= bytes; i += 32) {
                h0 = mix(h0, word(p + i));
                h1 = mix(h1, word(p + i + 8));
                h2 = mix(h2, word(p + i + 16));
                h3 = mix(h3, word(p + i + 24));
            }
            hash_[0] = h0;
            hash_[1] = h1;
            hash_[2] = h2;
            hash_[3] = h3;
        }
        while (i + 8 <= bytes) i += step(word(p + i));
        if (i < bytes) {
            std::uint64_t w = 0;
            std::memcpy(&w, p + i, bytes - i);
            step(w);
        }
    }

    std::uint64_t value() const {
        if (lanes_ == 1) return hash_[0];
        std::uint64_t h = kBasis;
        for (std::uint64_t lane : hash_) h = mix(h, lane);
        return h;
    }

  private:
    static constexpr std::uint64_t kBasis = 0xcbf29ce484222325ULL, kPrime = 0x100000001b3ULL;
    static std::uint64_t mix(std::uint64_t h, std::uint64_t w) { return (h ^ w) * kPrime; }
    static std::uint64_t word(const unsigned char* p) {
        std::uint64_t w;
        std::memcpy(&w, p, 8);
        return w;
    }
    // One word into the next lane; returns the bytes taken (8).
    std::size_t step(std::uint64_t w) {
        hash_[next_] = mix(hash_[next_], w);
        next_ = (next_ + 1) % lanes_;
        return 8;
    }

    std::uint64_t hash_[4] = {kBasis, kBasis, kBasis, kBasis};
    unsigned lanes_;
    unsigned next_ = 0;
};

}  // namespace vg::app
