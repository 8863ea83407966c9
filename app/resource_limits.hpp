#pragma once
// What a machine can simulate: a run file is refused before any work, with the limit it breaks
// named, when
// - the box is so large against a disk that double-precision positions cannot resolve the overlap
//   tolerance (eta0 = 1e-300 once spun in the calendar for ever);
// - its time scales make it degenerate: the work the run asks for, estimated in collisions from
//   the fastest time scale of the gas (mean free time at the driving speed, the bounce time on the
//   floor under gravity), is beyond days of computing (walls.velocity = 1e8: 10^14 collisions;
//   gravity = 1e10: a disk bounces every 2e-10 time units);
// - the memory it would allocate (disks, cells, calendar, observables, and for `render` the frame
//   buffers and the GL stack) exceeds what this process may use: the smaller of physical memory and
//   the address-space limit (ulimit -v), less what the process already holds.
// The estimates are upper bounds on the rate of events, so a refused run would have been hopeless
// and an accepted one is not promised to be fast.

#include <cstddef>
#include <string>

#include "app/run_file/run_file.hpp"

namespace vg::app {

// Largest box side in units of the largest diameter: positions near 1e6 are resolved to 1.2e-10,
// a tenth of the default overlap tolerance (engine.overlap_tolerance = 1e-9).
inline constexpr double kLargestBoxInDiameters = 1e6;
// Most pair collisions a run may ask for: about 6 days at 2 million collisions per second.
inline constexpr double kMostCollisions = 1e12;

// The memory a process may still allocate: min(physical memory, RLIMIT_AS) less its current
// virtual size (0 if neither is known).
std::size_t memory_available_to_process();

struct RenderCost {
    int width = 0, height = 0;
    int queue = 0;                // snapshots buffered between engine and renderer
    double simulated_time = 0.0;  // --start + frames x --frame-dt (render has no equilibration)
};

// Estimated peak bytes of the World and the run's observables (and of the renderer when `render`
// is given: frame images, the snapshot queue, trails, llvmpipe's fixed cost).
double estimated_bytes(const RunFile& run, const WorldDef& resolved, const RenderCost* render = nullptr);

// Throws UsageError naming the limit when `run` cannot be simulated sensibly (see above).
// available_bytes = 0 skips the memory check.
void require_simulable(const RunFile& run, std::size_t available_bytes, const RenderCost* render = nullptr);

}  // namespace vg::app
