#pragma once
// Builds the World of a user's definition, turning every refusal into UsageError (exit 2, input the
// user must change):
// - check() fails: the message names the parameter;
// - the start cannot be placed (random insertion or a lattice cannot reach that packing
//   fraction), which check() cannot know without trying: the World throws std::invalid_argument
//   naming eta0;
// - the machine has too little memory for that many disks: refused before allocating (a run that
//   allocates first may be killed by the kernel with no message at all), or caught as bad_alloc.

#include <cstddef>
#include <functional>

#include "engine/world.hpp"
#include "engine/world_def.hpp"

namespace vg::app {

// Peak memory of a World per disk, measured with `vibrogas bench --n 1000000` (226 B/disk, the
// whole process), rounded up for multi-species tables and observers.
inline constexpr double kBytesPerDisk = 260.0;

// The physical memory of this machine, in bytes (0 if unknown).
std::size_t physical_memory();

// available_bytes: the memory the World may use (physical_memory() by default; 0 = no check).
World make_world(const WorldDef& def, std::size_t available_bytes = physical_memory());
// The same, asking `stop` during start-up (placement, cells, calendar): throws vg::Stopped when
// it answers true, so a signal during a long start-up is seen at once.
World make_world(const WorldDef& def, const std::function<bool()>& stop,
                 std::size_t available_bytes = physical_memory());

}  // namespace vg::app
