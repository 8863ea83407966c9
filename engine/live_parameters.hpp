#pragma once
// The parameters of a World that can change while it runs, without a new world: restitution,
// the walls' kinds (among elastic, sawtooth and thermal) with their v0 and T0, gravity and
// white-noise driving. Everything else (disks, box, species, sinusoidal walls, a periodic y) fixes
// the cell grid or the particles and needs a new World.
//
// World::set_live_parameters applies them at the current time, which is an event boundary (after
// advance_to, every event up to now is resolved and none is half done): every disk is brought to
// now under the old gravity, the tables are rebuilt and every event is predicted again, so the
// trajectory after the change is the one a World built with the new parameters would follow from
// this state. The same state and the same change give the same bits.

#include <vector>

#include "engine/world_def.hpp"

namespace vg {

struct LiveParameters {
    std::vector<double> alpha;    // ns x ns normal restitution, row-major (as in a resolved WorldDef)
    std::vector<double> alpha_t;  // ns x ns tangential restitution (-1 = smooth)
    WallDef bottom, top;
    double gravity = 0.0;
    DrivingDef driving;
};

// The live part of a resolved definition.
LiveParameters live_parameters(const WorldDef& resolved);

// `resolved` with the live part replaced by `p`.
WorldDef with_live_parameters(WorldDef resolved, const LiveParameters& p);

}  // namespace vg
