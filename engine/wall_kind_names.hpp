#pragma once
// The names of the wall kinds (engine/world_def.hpp's WallKind): the run file's `kind` values, and
// what the renderer and output files call a wall. "vibrating" is an accepted alias of "sawtooth".

#include "engine/enum_names.hpp"
#include "engine/world_def.hpp"

namespace vg {

inline constexpr Choice<WallKind> kWallKindNames[] = {
    {"periodic", WallKind::Periodic},  {"elastic", WallKind::Elastic}, {"sawtooth", WallKind::Sawtooth},
    {"vibrating", WallKind::Sawtooth}, {"thermal", WallKind::Thermal}, {"sinusoidal", WallKind::Sinusoidal}};

}  // namespace vg
