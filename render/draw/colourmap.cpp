#include "render/draw/colourmap.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

#include "render/gl/embedded_files.hpp"

namespace vg::render {
namespace {

std::uint8_t to_byte(double v) {
    return static_cast<std::uint8_t>(std::lround(std::clamp(v, 0.0, 1.0) * 255.0));
}

// The table of `id` is assets/colourmaps/<name>.csv.
Colourmap parse(ColourmapId id) {
    const std::string file = std::string(colourmap_name(id)) + ".csv";
    const auto text = embedded_file(file);
    if (!text) throw std::runtime_error("colourmap table " + file + " was not embedded");
    std::istringstream in{std::string(*text)};
    std::vector<Rgba8> table;
    for (std::string line; std::getline(in, line);) {
        if (line.empty() || line[0] == '#') continue;
        double r = 0, g = 0, b = 0;
        char c1 = 0, c2 = 0;
        std::istringstream fields(line);
        if (!(fields >> r >> c1 >> g >> c2 >> b))
            throw std::runtime_error("bad line in " + file + ": " + line);
        table.push_back({to_byte(r), to_byte(g), to_byte(b), 255});
    }
    if (table.empty()) throw std::runtime_error("colourmap table " + file + " is empty");
    return Colourmap(std::move(table));
}

}  // namespace

Rgba8 Colourmap::at(double t) const {
    if (!(t >= 0.0)) t = 0.0;  // also catches NaN
    if (t > 1.0) t = 1.0;
    const double u = t * static_cast<double>(table_.size() - 1);
    const auto k = static_cast<std::size_t>(u);
    if (k + 1 >= table_.size()) return table_.back();
    const double f = u - static_cast<double>(k);
    const Rgba8 a = table_[k], b = table_[k + 1];
    auto mix = [f](std::uint8_t x, std::uint8_t y) {
        return static_cast<std::uint8_t>(std::lround(x + f * (static_cast<double>(y) - x)));
    };
    return {mix(a.r, b.r), mix(a.g, b.g), mix(a.b, b.b), 255};
}

Rgba8 Colourmap::category(std::size_t k) const {
    if (k < table_.size()) return table_[k];
    const std::size_t j = k - table_.size();
    // Golden-angle steps (0.381966 of a turn) and three brightnesses: the 20 first categories of
    // tab10 are at least 64 apart (sum of the channel differences), the 30 first 40.
    const double hue = std::fmod(0.381966 * static_cast<double>(j), 1.0) * 6.0;
    const double brightness[3] = {0.9, 0.7, 0.5};
    const double value = brightness[j % 3], saturation = 0.7;
    // HSV to RGB.
    const double c = value * saturation, x = c * (1.0 - std::fabs(std::fmod(hue, 2.0) - 1.0)), m = value - c;
    const int sector = static_cast<int>(hue) % 6;
    const double rgb[6][3] = {{c, x, 0}, {x, c, 0}, {0, c, x}, {0, x, c}, {x, 0, c}, {c, 0, x}};
    return {to_byte(rgb[sector][0] + m), to_byte(rgb[sector][1] + m), to_byte(rgb[sector][2] + m), 255};
}

std::string_view colourmap_name(ColourmapId id) {
    return name_of(kColourmaps, id);
}

const Colourmap& colourmap(ColourmapId id) {
    // In ColourmapId order.
    static const Colourmap maps[] = {parse(ColourmapId::Viridis), parse(ColourmapId::Magma),
                                     parse(ColourmapId::Coolwarm), parse(ColourmapId::Tab10)};
    return maps[static_cast<std::size_t>(id)];
}

}  // namespace vg::render
