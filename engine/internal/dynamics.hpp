#pragma once
// The event loop on a WorldState: prediction, and resolution of the next event.
//
// Where each event happens: event kind -> predictor -> resolver -> kernel -> test. Functions are in
// dynamics.cpp, kernels in engine/kernels/, tests in tests/engine/.
//   Collision:  scan_pairs (from predict, or resolve_crossing's partial rescan) -> resolve_collision
//               -> pair_time.hpp pair_collision_time, collision_law.hpp collide_smooth / collide_rough
//               -> pair_time_test, collision_law_test, event_completeness_test
//   WallBottom, WallTop:  own_event_straight, or own_event_curved -> wall_events (under gravity or
//               with a sinusoidal wall) -> resolve_wall
//               -> wall_law.hpp bottom_wall_time / top_wall_time, elastic_wall / sawtooth_wall /
//               thermal_wall; sinusoidal_wall.hpp sinusoidal_wall_time
//               -> wall_law_test, gravity_test, sinusoidal_wall_test
//   CellCross:  x_exit, own_event_straight / own_event_curved -> resolve_crossing
//               -> free_flight.hpp time_to_rise / time_to_fall; internal/cell_grid.hpp entering
//               -> cell_grid_test, event_completeness_test
//   Recheck:    wall_events (sinusoidal wall beyond its search horizon) -> predict -> (none)
//               -> sinusoidal_wall_test
//   driving kick (calendar slot drive_slot): resolve_kick schedules the next -> resolve_kick
//               -> rng.hpp normal -> driven_test
// process_next_event pops the calendar (internal/event_queue.hpp) and dispatches on the kind;
// a popped Collision whose partner changed since prediction is stale and only re-predicts.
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

#include "engine/internal/world_state.hpp"

namespace vg {

// Brings every particle slot into the calendar (after construction or a restore).
void predict_all(WorldState& s);

// Removes the centre-of-mass velocity (drift of a driven gas) and re-predicts everything.
void remove_drift(WorldState& s);

// Pops and resolves the earliest event; advances the clock to its time.
void process_next_event(WorldState& s);

}  // namespace vg
