#pragma once
// Extended XYZ (the format OVITO and ASE read) from a trajectory: per frame a count line, a comment
// line of key=value pairs, and one line per disk:
//
//   500
//   Lattice="lx 0.0 0.0 0.0 ly 0.0 0.0 0.0 1.0" Properties=species:S:1:pos:R:3:velo:R:3:spin:R:1:radius:R:1
//   Time=12.5 pbc="T F F" A 1.234567890 5.678901234 0 0.1 -0.2 0 0.03 0.5
//
// The 2-D box is the x-y face of a 3-D cell of height 1 (z = 0, v_z = 0); pbc is periodic in x,
// and in y only without walls; spin is the angular velocity omega, radius half the diameter.
// Numbers have 10 significant digits from a double-precision trajectory, 9 from a single-precision
// one (float's max_digits10: each printed number reads back as the stored float exactly, and
// nothing past what was stored is printed). Time and box are always 10 (stored as doubles).

#include <cstdint>
#include <iosfwd>
#include <optional>

#include "app/trajectory/trajectory_reader.hpp"
#include "engine/snapshot.hpp"

namespace vg::app {

inline constexpr int kXyzDigits = 10;       // numbers stored as doubles
inline constexpr int kXyzSingleDigits = 9;  // particle data stored as floats
inline int xyz_digits(TrajectoryPrecision p) {
    return p == TrajectoryPrecision::Single ? kXyzSingleDigits : kXyzDigits;
}

struct XyzSelection {
    std::uint64_t every = 1;     // every K-th frame of those in [from, to]
    std::optional<double> from;  // first time (inclusive); unset = the first frame
    std::optional<double> to;    // last time (inclusive); unset = the last frame
};

// `digits`: significant digits of the particle columns (xyz_digits of the trajectory's precision).
void write_xyz_frame(const Snapshot& s, std::ostream& out, int digits = kXyzDigits);

// Writes the selected frames of `reader` to `out`, one frame in memory at a time; returns how many.
std::uint64_t write_xyz(const TrajectoryReader& reader, const XyzSelection& selection, std::ostream& out);

}  // namespace vg::app
