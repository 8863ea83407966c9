#pragma once
// The layout of DIR/trajectory.h5, an H5MD 1.1 file (h5md.nongnu.org), shared by the writer and
// the reader. N disks, F frames:
//
//   /h5md                      +version = [1, 1]
//     /author                  +name (the USER running vibrogas)
//     /creator                 +name = "vibrogas", +version = "<version> (<git revision>)"
//   /particles/all
//     /box                     +dimension = 2, +boundary = ["periodic", "none" | "periodic"]
//       edges: Float[2]        lx, ly (y is "none" between walls: ly is then where the walls rest)
//     /position                step: Integer[F], time: Float[F], value: Real[F][N][2]
//     /velocity                step, time (hard links to position's), value: Real[F][N][2]
//     /spin                    step, time (links), value: Real[F][N]: angular velocity omega
//                              (a vibrogas element; H5MD allows non-specified ones). Absent when
//                              every disk is smooth (every alpha_t = -1) and every spin is zero at
//                              t = 0: spins then stay zero, and the reader gives zeros.
//     (Real: float32 or float64, output.trajectory_precision "single" | "double"; H5MD allows
//     any float type, and readers convert. Time, walls and box are always float64.)
//     species: Integer[N]      index into the species table below (time-independent: disks never
//                              change species)
//   /observables
//     /walls                   step, time (links), value: Float[F][2]: bottom and top wall surface
//     /collisions              step, time (links), value: Integer[F]: pair collisions since t = 0
//   /parameters/vibrogas       +format = 2, +trajectory_every, +wall_kinds[2], +wall_reach[2],
//                              +species_name[S], +species_mass[S], +species_diameter[S],
//                              +species_inertia[S], +alpha (resolved pair restitutions)
//     run_file: String[]       the run file after defaults, as JSON (app/run_file.hpp to_json)
//     frame_checksum: Integer[F]  FNV-1a of each frame's data as stored (frame_checksum.hpp)
//
// Formats: 1 had float64 particle data, always a spin dataset, and a one-chain checksum; 2 (since
// the precision option) allows float32 and no spin, and its checksum has four lanes. The reader
// reads both (each with its checksum), a resumed run appends in its file's format, and a format-1
// reader refuses a format-2 file by name instead of failing its checksums.
//
// step k is frame k, at time k * trajectory_every (an event-driven run has no integration step).
//
// Writing (TrajectoryWriter): the file is DIR/trajectory.h5.partial while the run writes it, in
// HDF5's single-writer/multiple-reader (SWMR) mode with the latest file format, so the file on
// disk is consistent whenever the writer dies. Frames are written in batches (~4 MiB, or what
// gathered in a second of wall time), each written by the writer's own thread and followed by
// H5Fflush; every frame carries a checksum
// (frame_checksum.hpp). A batch is written value by value, then checksums, then time, then step,
// so the frames complete are the fewest rows of any dataset whose checksum matches. At the end
// (complete or stopped by a signal) the file is closed and renamed to trajectory.h5, replacing an
// earlier one. A killed run leaves the .partial file, readable (SWMR) to its last complete frame
// even when it was cut short afterwards, and a new run refuses to write over it.

namespace vg::app::h5md {

inline constexpr const char* kPartialSuffix = ".partial";
inline constexpr int kFormat = 2;        // /parameters/vibrogas +format, as written
inline constexpr int kOldestFormat = 1;  // the oldest the reader reads

inline constexpr const char* kParticles = "particles/all";
inline constexpr const char* kBox = "particles/all/box";
inline constexpr const char* kPosition = "particles/all/position";
inline constexpr const char* kVelocity = "particles/all/velocity";
inline constexpr const char* kSpin = "particles/all/spin";
inline constexpr const char* kSpecies = "particles/all/species";
inline constexpr const char* kWalls = "observables/walls";
inline constexpr const char* kCollisions = "observables/collisions";
inline constexpr const char* kParameters = "parameters/vibrogas";

}  // namespace vg::app::h5md
