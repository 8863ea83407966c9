#pragma once
// Perceptual colourmaps (viridis, magma, the diverging coolwarm) and the categorical species palette,
// read from the CSV tables in assets/colourmaps/ that are embedded into the binary.

#include <cstdint>
#include <string_view>
#include <vector>

#include "engine/enum_names.hpp"

namespace vg::render {

struct Rgba8 {
    std::uint8_t r = 0, g = 0, b = 0, a = 255;
    friend bool operator==(Rgba8, Rgba8) = default;
};

enum class ColourmapId { Viridis, Magma, Coolwarm, Tab10 };
// Each map's name, which is also its file's (assets/colourmaps/<name>.csv).
inline constexpr Choice<ColourmapId> kColourmaps[] = {{"viridis", ColourmapId::Viridis},
                                                      {"magma", ColourmapId::Magma},
                                                      {"coolwarm", ColourmapId::Coolwarm},
                                                      {"tab10", ColourmapId::Tab10}};

class Colourmap {
  public:
    explicit Colourmap(std::vector<Rgba8> table) : table_(std::move(table)) {}
    // Colour at t in [0, 1] (clamped), linear interpolation between table entries.
    Rgba8 at(double t) const;
    // Entry k of a categorical palette. Beyond the table (an 11th species of tab10), colours of
    // their own: hues a golden angle (137.5 degrees) apart at three brightnesses in turn, so no
    // two categories share a colour.
    Rgba8 category(std::size_t k) const;
    std::size_t size() const { return table_.size(); }

  private:
    std::vector<Rgba8> table_;
};

// The named map, parsed once from its embedded table (thread-safe).
const Colourmap& colourmap(ColourmapId id);
std::string_view colourmap_name(ColourmapId id);

}  // namespace vg::render
