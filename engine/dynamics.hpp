#pragma once
// The event loop on a WorldState: prediction, and resolution of the next event. Internal.
//
// Design note (one future event per particle, lazy invalidation). Each particle i holds one
// event ev[i] (the earliest thing it will do given everyone's current trajectories), and the
// calendar is keyed by these times. Prediction of i scans its 3x3 cells; a pair collision with j
// is only taken if it precedes j's own next event, and then it is written into both slots (the
// partner's old event, if any, is left to go stale). A collision event stores the partner's
// collision counter; when popped with a changed counter it is stale and the particle is simply
// re-predicted. This is exact because a particle's stored event time is a lower bound of
// everything it can do that nobody else has reported: its own wall and cell times were candidates
// when it was predicted, and any particle whose trajectory changes re-predicts and overrides its
// neighbours' events when it finds an earlier collision with them.

#include <cstdint>

#include "engine/world_state.hpp"

namespace vg {

// Brings every particle slot into the calendar (after construction or a restore).
void predict_all(WorldState& s);

// Removes the centre-of-mass velocity (drift of a driven gas) and re-predicts everything.
void remove_drift(WorldState& s);

// Pops and resolves the earliest event; advances the clock to its time.
void process_next_event(WorldState& s);

// Throws EngineError on any overlap, particle outside the box or outside its cell, or a broken
// calendar.
void validate_state(const WorldState& s);

}  // namespace vg
