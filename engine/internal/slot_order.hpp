#pragma once
// Keeping particle slots in cell order. Internal.
//
// Design note. The pair scan reads every particle of 9 cells; when slots are in creation order
// those reads are scattered over all of memory and, past a few thousand disks, most of them miss
// the caches (profiles showed the first load of the partner's record as the single hottest
// instruction). Every so often the slots are therefore renumbered in cell order (a counting sort,
// O(N + cells)): disks of one cell become neighbours in memory and a 3x3 scan touches three short
// runs. Each particle keeps its public index in Particle::id, so records and snapshots never see
// the renumbering. Sorting happens at event boundaries only and is itself deterministic.

#include "engine/internal/world_state.hpp"

namespace vg {

// Renumbers the slots in cell order and schedules the next sort.
void sort_slots_by_cell(WorldState& s);

}  // namespace vg
