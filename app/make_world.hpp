#pragma once
// Builds the World of a user's definition. The engine refuses a definition with
// std::invalid_argument naming the parameter: when check() fails, and also when the start cannot be
// placed (random insertion or a lattice cannot reach that packing fraction), which check() cannot
// know without trying. Both are input the user must change, so both become UsageError (exit 2).

#include "engine/world.hpp"
#include "engine/world_def.hpp"

namespace vg::app {

World make_world(const WorldDef& def);

}  // namespace vg::app
