#pragma once
// The engine's only source of randomness: xoshiro256** seeded through splitmix64.
// Written here rather than taken from <random> because the standard distributions are not
// specified bit for bit across library versions, and the whole state (four words) must be
// serialisable for bit-exact checkpoints.

#include <array>
#include <cstdint>

namespace vg {

class Rng {
  public:
    using State = std::array<std::uint64_t, 4>;

    explicit Rng(std::uint64_t seed = 0);

    std::uint64_t next_u64();
    // Uniform in [0, 1) with 53 random bits.
    double uniform();
    // Uniform in (0, 1]: safe as the argument of a logarithm.
    double uniform_pos();
    // Standard normal deviate (Box-Muller, one value per call so the state stays the four words).
    double normal();

    const State& state() const { return s_; }
    void set_state(const State& s) { s_ = s; }

  private:
    State s_{};
};
static_assert(sizeof(Rng) == 4 * sizeof(std::uint64_t), "the whole state is the four words");

// Independent stream for a labelled purpose (initial state, each wall, thermostat ...) so adding
// one consumer never shifts the random numbers another one sees.
std::uint64_t derive_seed(std::uint64_t seed, std::uint64_t stream);

}  // namespace vg
