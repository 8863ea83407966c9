#pragma once
// `vibrogas compare TRAJ_A TRAJ_B [--frame K] [--tolerance D] [--out DIR]`: frame K of two
// trajectories, side by side in DIR/frame_K.png (A left, B right, the most displaced disk circled
// in both), and the differences printed: disks that differ, largest displacement (minimum image),
// velocity and spin differences, walls, collisions, and the first frame whose stored checksum
// differs. Exit 0 when frame K agrees (bit for bit, or within --tolerance), 1 when it differs, 2
// for bad input (not trajectories, different N or box, K out of range).

#include "app/compare/compare_command.hpp"

namespace vg::app {

int compare_trajectories(const CompareOptions& options);

}  // namespace vg::app
