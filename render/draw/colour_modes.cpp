#include "render/draw/colour_modes.hpp"

#include <algorithm>
#include <cmath>

#include "engine/species_label.hpp"

namespace vg::render {
namespace {

// The q-quantile of |values| (q in [0, 1]) by partial sort of a copy.
double abs_quantile(std::vector<double> values, double q) {
    if (values.empty()) return 0.0;
    for (double& v : values) v = std::fabs(v);
    const auto k = static_cast<std::size_t>(q * static_cast<double>(values.size() - 1));
    std::nth_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(k), values.end());
    return values[k];
}

void map_values(const std::vector<double>& v, const ColourScale& scale, std::vector<Rgba8>& out) {
    const Colourmap& map = colourmap(scale.map);
    const double span = scale.hi - scale.lo;
    out.resize(v.size());
    for (std::size_t i = 0; i < v.size(); ++i) out[i] = map.at(span > 0 ? (v[i] - scale.lo) / span : 0.5);
}

}  // namespace

std::optional<ColourMode> parse_colour_mode(std::string_view name) {
    return value_of(kColourModes, name);
}

std::string_view colour_mode_name(ColourMode mode) {
    return name_of(kColourModes, mode);
}

int temperature_slabs(std::size_t particles) {
    return static_cast<int>(std::clamp<std::size_t>(particles / 40, 1, 64));
}

double nice_ceiling(double v) {
    if (!(v > 0.0) || !std::isfinite(v)) return 1.0;
    const double decade = std::pow(10.0, std::floor(std::log10(v)));
    for (double m : {1.0, 2.0, 2.5, 5.0, 10.0}) {
        if (m * decade >= v * (1.0 - 1e-12)) return m * decade;
    }
    return 10.0 * decade;
}

ColourScale colour_particles(const Snapshot& s, ColourMode mode, const ColourRange& range,
                             std::vector<Rgba8>& out, std::optional<ColourmapId> map) {
    const std::size_t n = s.size();
    ColourScale scale;
    if (mode == ColourMode::Species) {
        scale.map = ColourmapId::Tab10;
        scale.label = "species";
        for (std::size_t k = 0; k < s.species.size(); ++k) {
            scale.categories.push_back(species_label(s.species[k].name, k));
        }
        scale.lo = 0;
        scale.hi = static_cast<double>(std::max<std::size_t>(s.species.size(), 1));
        const Colourmap& palette = colourmap(ColourmapId::Tab10);
        std::vector<Rgba8> of_species;  // one per species, not per disk (beyond 10 a colour is computed)
        for (std::size_t k = 0; k < std::max<std::size_t>(s.species.size(), 1); ++k)
            of_species.push_back(palette.category(k));
        out.resize(n);
        for (std::size_t i = 0; i < n; ++i)
            out[i] = s.species_of[i] < of_species.size() ? of_species[s.species_of[i]]
                                                         : palette.category(s.species_of[i]);
        return scale;
    }

    // The other modes: one scalar per particle through a continuous map.
    std::vector<double> value(n);
    auto mass = [&](std::size_t i) { return s.species.empty() ? 1.0 : s.species[s.species_of[i]].mass; };
    switch (mode) {
        case ColourMode::Species:
            break;  // handled above
        case ColourMode::Temperature: {
            // e_i / <e>(slab of y_i): 1 is a particle as hot as its surroundings.
            const int slabs = temperature_slabs(n);
            std::vector<double> sum(static_cast<std::size_t>(slabs), 0.0);
            std::vector<double> count(static_cast<std::size_t>(slabs), 0.0);
            std::vector<int> slab_of(n);
            for (std::size_t i = 0; i < n; ++i) {
                const double e = 0.5 * mass(i) * norm2(s.velocity[i]);
                value[i] = e;
                const int k = std::clamp(static_cast<int>(s.position[i].y / s.ly * slabs), 0, slabs - 1);
                slab_of[i] = k;
                sum[static_cast<std::size_t>(k)] += e;
                count[static_cast<std::size_t>(k)] += 1.0;
            }
            for (std::size_t i = 0; i < n; ++i) {
                const auto k = static_cast<std::size_t>(slab_of[i]);
                const double mean = sum[k] / count[k];
                value[i] = mean > 0 ? value[i] / mean : 1.0;
            }
            scale.map = ColourmapId::Magma;
            scale.label = "E / <E>(y)";
            scale.lo = range.lo.value_or(0.0);
            scale.hi = range.hi.value_or(3.0);
            break;
        }
        case ColourMode::Speed: {
            for (std::size_t i = 0; i < n; ++i) value[i] = norm(s.velocity[i]);
            scale.map = ColourmapId::Viridis;
            scale.label = "|v|";
            scale.lo = range.lo.value_or(0.0);
            scale.hi = range.hi.value_or(nice_ceiling(abs_quantile(value, 0.99)));
            break;
        }
        case ColourMode::Vx:
        case ColourMode::Spin: {
            const bool spin = mode == ColourMode::Spin;
            for (std::size_t i = 0; i < n; ++i) {
                value[i] = spin ? (i < s.omega.size() ? s.omega[i] : 0.0) : s.velocity[i].x;
            }
            const double a = nice_ceiling(abs_quantile(value, 0.99));
            scale.map = ColourmapId::Coolwarm;
            scale.label = spin ? "omega" : "v_x";
            scale.lo = range.lo.value_or(-a);
            scale.hi = range.hi.value_or(a);
            break;
        }
    }
    if (map && *map != ColourmapId::Tab10) scale.map = *map;
    map_values(value, scale, out);
    return scale;
}

}  // namespace vg::render
