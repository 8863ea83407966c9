#pragma once
// The event loop on a WorldState: prediction, and resolution of the next event. Internal.
//
// Design note (one future event per particle, lazy invalidation, partial rescans). Each particle i
// holds one event ev[i] (the earliest thing it will do given everyone's current trajectories) and
// the calendar is keyed by these times. A full prediction of i scans its 3x3 cells. A pair with j
// is kept only if it precedes j's own next event or j's next event is a cell crossing (both read
// from j's horizon, a copy in j's particle record, so a pair test touches one cache line); the best
// kept pair is remembered as i's candidate, and when it precedes i's own cell/wall event it becomes
// ev[i]. Nothing is written into j's slot: when i's event comes, the collision re-predicts both
// (writing it there too was measured to cost 4-6% of the instructions for no fewer stale events).
// A collision event stores the partner's collision counter; popped with a changed counter it is
// stale and the particle is re-predicted in full.
//
// A cell crossing does not change the trajectory, so it rescans only the row or column of cells
// that comes into reach and keeps the candidate, unless the candidate's partner has changed course
// (then it rescans in full). Why no collision is lost, for the earliest contact (i, j) at t*: take
// the later of (a) the last velocity change of i or j and (b) the last time they came into each
// other's reach. At that moment the particle that changed course, or the one that crossed into
// reach, tested the pair with both final trajectories. It either kept the pair (so its candidate,
// and its event, are at most t*) or rejected it because the other's next event, before t*, is not
// a crossing: then the other rescans in full before t* and the argument repeats. A kept candidate
// survives partial rescans; if its partner changes course, the candidate's event is stale or the
// next crossing sees the changed counter, and both rescan in full before t*. Pair rejection against
// a crossing is what the partial rescan must never rely on: the crossing would not look again.
//
#include <cstdint>

#include "engine/world_state.hpp"

namespace vg {

// Brings every particle slot into the calendar (after construction or a restore).
void predict_all(WorldState& s);

// Removes the centre-of-mass velocity (drift of a driven gas) and re-predicts everything.
void remove_drift(WorldState& s);

// Pops and resolves the earliest event; advances the clock to its time.
void process_next_event(WorldState& s);

}  // namespace vg
