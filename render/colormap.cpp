#include "render/colormap.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

#include "render/embedded_files.hpp"

namespace vg::render {
namespace {

std::uint8_t to_byte(double v) { return static_cast<std::uint8_t>(std::lround(std::clamp(v, 0.0, 1.0) * 255.0)); }

// The table of `id` is assets/colormaps/<name>.csv.
Colormap parse(ColormapId id) {
    const std::string file = std::string(colormap_name(id)) + ".csv";
    const auto text = embedded_file(file);
    if (!text) throw std::runtime_error("colormap table " + file + " was not embedded");
    std::istringstream in{std::string(*text)};
    std::vector<Rgba8> table;
    for (std::string line; std::getline(in, line);) {
        if (line.empty() || line[0] == '#') continue;
        double r = 0, g = 0, b = 0;
        char c1 = 0, c2 = 0;
        std::istringstream fields(line);
        if (!(fields >> r >> c1 >> g >> c2 >> b)) throw std::runtime_error("bad line in " + file + ": " + line);
        table.push_back({to_byte(r), to_byte(g), to_byte(b), 255});
    }
    if (table.empty()) throw std::runtime_error("colormap table " + file + " is empty");
    return Colormap(std::move(table));
}

}  // namespace

Rgba8 Colormap::at(double t) const {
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

std::string_view colormap_name(ColormapId id) {
    switch (id) {
        case ColormapId::Viridis: return "viridis";
        case ColormapId::Magma: return "magma";
        case ColormapId::Coolwarm: return "coolwarm";
        case ColormapId::Tab10: return "tab10";
    }
    return "?";
}

const Colormap& colormap(ColormapId id) {
    // In ColormapId order.
    static const Colormap maps[] = {parse(ColormapId::Viridis), parse(ColormapId::Magma), parse(ColormapId::Coolwarm),
                                    parse(ColormapId::Tab10)};
    return maps[static_cast<std::size_t>(id)];
}

}  // namespace vg::render
