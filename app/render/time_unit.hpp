#pragma once
// The unit of simulated time a run is measured in, for frame headers (`render`, `explore`).

#include <string>

#include "engine/world_def.hpp"

namespace vg::app {

// The unit of time (DESIGN.md: mass 1, diameter 1, v0 = 1 or T0 = 1): sigma/v0 with a sawtooth or
// sinusoidal wall, sigma (m/T0)^1/2 with thermal walls alone, nothing stated otherwise.
inline std::string time_unit(const WorldDef& d) {
    auto vibrating = [](WallKind k) { return k == WallKind::Sawtooth || k == WallKind::Sinusoidal; };
    if (vibrating(d.bottom.kind) || vibrating(d.top.kind)) return "sigma/v0";
    if (d.bottom.kind == WallKind::Thermal || d.top.kind == WallKind::Thermal) return "sigma (m/T0)^1/2";
    return "";
}

}  // namespace vg::app
