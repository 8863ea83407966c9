#pragma once
// `vibrogas compare TRAJ_A TRAJ_B --frame K`, the numbers: how far frame K of one trajectory is
// from frame K of the other, disk by disk (disk i of A against disk i of B: a trajectory keeps its
// disks' order). Displacements take the minimum image across a periodic side (x always; y when the
// box has no walls), so a disk that crossed the seam in one run only counts as near.
// The picture is trajectory_compare.cpp's.

#include <cstdint>
#include <optional>
#include <string>

#include "app/trajectory/trajectory_reader.hpp"
#include "engine/snapshot.hpp"

namespace vg::app::compare {

// d wrapped into [-period / 2, period / 2]: the shortest signed separation on a circle.
double minimum_image(double d, double period);

// The largest of a per-disk difference, and the disk that has it.
struct LargestDifference {
    double value = 0.0;
    std::size_t disk = 0;
};

struct FrameComparison {
    std::size_t disks = 0;
    std::size_t disks_differing = 0;  // any bit of position, velocity or spin differs
    LargestDifference displacement;   // |r_B - r_A|, minimum image
    double rms_displacement = 0.0;
    LargestDifference velocity;  // |v_B - v_A|
    LargestDifference spin;      // |omega_B - omega_A|
    double walls = 0.0;          // largest |wall_y_B - wall_y_A| of the two walls
    double time_a = 0.0, time_b = 0.0;
    std::uint64_t collisions_a = 0, collisions_b = 0;
    bool same_species = true;  // every disk of the same species in both
    bool identical = false;    // every bit of the frame's data (time, walls, disks) is the same
};

// Precondition: a and b hold the same number of disks in boxes of the same size (check_comparable).
FrameComparison compare_frames(const Snapshot& a, const Snapshot& b);

// Empty when the two trajectories can be compared frame by frame; else what differs, in one line
// (disk counts, box edges, periodic or walled y).
std::string comparability_problem(const TrajectoryReader& a, const TrajectoryReader& b);

// Why the two files' frame checksums say nothing about each other ("" if they do): other formats
// (another checksum) or other stored data (single and double precision, spins stored or not).
std::string checksums_incomparable(const TrajectoryReader& a, const TrajectoryReader& b);

// The first frame, of those both hold, whose stored checksums differ (none: all agree).
std::optional<std::uint64_t> first_differing_frame(const TrajectoryReader& a, const TrajectoryReader& b);

// Whether the frames agree within `tolerance` (0: bit for bit): displacement (diameters),
// velocity (v0), spin (v0 / diameter) and walls all within it, at the same time.
bool frames_agree(const FrameComparison& c, double tolerance);

}  // namespace vg::app::compare
