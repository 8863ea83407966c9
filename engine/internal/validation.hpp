#pragma once
// The validation mode (engine.validate_every): a check of the whole system, O(N), run every K events.

#include "engine/internal/world_state.hpp"

namespace vg {

// Throws EngineError on any overlap, particle through a wall or outside its cell, non-finite value,
// or a broken calendar.
void validate_state(const WorldState& s);

}  // namespace vg
