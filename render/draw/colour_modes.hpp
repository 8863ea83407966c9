#pragma once
// How disks are coloured: a closed set of modes, each a per-particle scalar through a colourmap
// (or the species palette), plus the scale the colour bar shows.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "engine/enum_names.hpp"
#include "engine/snapshot.hpp"
#include "render/draw/colourmap.hpp"

namespace vg::render {

enum class ColourMode {
    Species,      // categorical palette, one colour per species
    Temperature,  // translational kinetic energy over its local mean at that height (magma)
    Speed,        // |v| (viridis)
    Vx,           // horizontal velocity v_x (diverging, symmetric about 0)
    Spin,         // angular velocity omega (diverging, symmetric about 0)
};

// The names --color takes; "ke" is an alias of temperature.
inline constexpr Choice<ColourMode> kColourModes[] = {
    {"species", ColourMode::Species}, {"temperature", ColourMode::Temperature},
    {"ke", ColourMode::Temperature},  {"speed", ColourMode::Speed},
    {"vx", ColourMode::Vx},           {"spin", ColourMode::Spin}};
std::optional<ColourMode> parse_colour_mode(std::string_view name);
std::string_view colour_mode_name(ColourMode mode);

struct ColourScale {
    ColourmapId map = ColourmapId::Viridis;
    double lo = 0.0, hi = 1.0;            // values at the two ends of the colour bar
    std::string label;                    // colour bar label, e.g. "|v|"
    std::vector<std::string> categories;  // species names when the map is categorical
    bool categorical() const { return map == ColourmapId::Tab10; }
};

struct ColourRange {
    std::optional<double> lo, hi;  // fixed ends; unset = from the data (rounded to a nice number)
};

// Local means for the temperature mode are taken over this many equal slabs in y (at least ~40
// particles per slab on average, at most 64 slabs).
int temperature_slabs(std::size_t particles);

// Fills `out` with one colour per particle of `s` and returns the scale used. `map` replaces the
// mode's own colourmap (magma for temperature, viridis for speed, coolwarm for vx and spin) in the
// continuous modes; species always use the categorical palette.
ColourScale colour_particles(const Snapshot& s, ColourMode mode, const ColourRange& range,
                             std::vector<Rgba8>& out, std::optional<ColourmapId> map = std::nullopt);

// The colourmaps a continuous mode may use instead of its own (all but the categorical tab10).
inline constexpr Choice<ColourmapId> kContinuousColourmaps[] = {
    {"viridis", ColourmapId::Viridis}, {"magma", ColourmapId::Magma}, {"coolwarm", ColourmapId::Coolwarm}};

// Smallest of {1, 2, 2.5, 5} x 10^k that is >= v (v > 0); 1 for v <= 0.
double nice_ceiling(double v);

}  // namespace vg::render
