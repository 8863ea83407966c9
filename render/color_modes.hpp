#pragma once
// How disks are coloured: a closed set of modes, each a per-particle scalar through a colormap
// (or the species palette), plus the scale the colour bar shows.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "engine/snapshot.hpp"
#include "render/colormap.hpp"

namespace vg::render {

enum class ColorMode {
    Species,      // categorical palette, one colour per species
    Temperature,  // translational kinetic energy over its local mean at that height (magma)
    Speed,        // |v| (viridis)
    Vx,           // horizontal velocity v_x (diverging, symmetric about 0)
    Spin,         // angular velocity omega (diverging, symmetric about 0)
};

// Accepted names: species, temperature (alias ke), speed, vx, spin.
std::optional<ColorMode> parse_color_mode(std::string_view name);
std::string_view color_mode_name(ColorMode mode);
inline constexpr std::string_view kColorModeNames = "species, temperature, speed, vx, spin";

struct ColorScale {
    ColormapId map = ColormapId::Viridis;
    double lo = 0.0, hi = 1.0;            // values at the two ends of the colour bar
    std::string label;                    // colour bar label, e.g. "|v|"
    std::vector<std::string> categories;  // species names when the map is categorical
    bool categorical() const { return map == ColormapId::Tab10; }
};

struct ColorRange {
    std::optional<double> lo, hi;  // fixed ends; unset = from the data (rounded to a nice number)
};

// Local means for the temperature mode are taken over this many equal slabs in y (at least ~40
// particles per slab on average, at most 64 slabs).
int temperature_slabs(std::size_t particles);

// Fills `out` with one colour per particle of `s` and returns the scale used.
ColorScale color_particles(const Snapshot& s, ColorMode mode, const ColorRange& range,
                           std::vector<Rgba8>& out);

// Smallest of {1, 2, 2.5, 5} x 10^k that is >= v (v > 0); 1 for v <= 0.
double nice_ceiling(double v);

}  // namespace vg::render
