#pragma once
// Reads an H5MD trajectory written by TrajectoryWriter (layout: h5md_layout.hpp) back into
// Snapshots: the one reader of `vibrogas render TRAJ`, `vibrogas export` and the tests.
//
// Opening checks the layout before reading any frame (groups, datasets, ranks, shapes, types,
// species indices, a box with positive edges), so a damaged or foreign file is refused in one line
// (h5::TrajectoryError) instead of being read as garbage. The frames counted are the complete ones:
// the fewest rows of any dataset, then only rows HDF5 can read with their chunks present, their
// frame checksums right (frame_checksum.hpp), and strictly increasing times. A file killed
// mid-run, or cut short after a crash, is read up to its last complete frame, and warnings() says what was
// left out. Memory: the per-frame scalars (time, step, walls, collisions) are read at open; particle data one
// frame at a time.

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "app/run_file/run_file.hpp"
#include "app/trajectory/frame_checksum.hpp"
#include "app/trajectory/h5.hpp"
#include "engine/snapshot.hpp"

namespace vg::app {

// True for names `vibrogas render` takes as a trajectory: *.h5 and *.h5.partial.
bool is_trajectory_path(const std::string& path);

class TrajectoryReader {
  public:
    explicit TrajectoryReader(const std::filesystem::path& path);

    std::size_t size() const { return n_; }                     // disks per frame
    std::uint64_t frames() const { return frames_; }            // complete frames
    std::uint64_t recorded() const { return recorded_; }        // rows the datasets claim (>= frames)
    const std::vector<double>& times() const { return time_; }  // of the complete frames
    double every() const { return every_; }
    const std::string& run_file_json() const { return run_file_json_; }
    const std::vector<double>& alpha() const { return alpha_; }
    const std::string& creator() const { return creator_; }
    const std::vector<std::string>& warnings() const { return warnings_; }
    // The float type of the stored positions and velocities (format 1 files: double).
    TrajectoryPrecision precision() const {
        return position_bytes_ == 4 ? TrajectoryPrecision::Single : TrajectoryPrecision::Double;
    }
    int format() const { return format_; }  // /parameters/vibrogas +format
    // False when the file has no spin dataset (smooth disks): frames then have zero spins.
    bool has_spin() const { return spin_.valid(); }
    // The stored checksum of complete frame k < frames() (frame_checksum.hpp): equal checksums mean
    // equal frames, short of a 64-bit collision.
    std::uint64_t checksum(std::uint64_t k) const { return checksums_[k]; }

    // Frame k < frames() into `out` (buffers reused). Throws h5::TrajectoryError if HDF5 cannot read
    // it after all (a chunk damaged in the middle of the file).
    void read_frame(std::uint64_t k, Snapshot& out) const;
    Snapshot frame(std::uint64_t k) const;

    // The first complete frame at time >= t (frames() if none).
    std::uint64_t first_at_or_after(double t) const;

  private:
    bool particles_readable(std::uint64_t k) const;
    // Reads frame k's particle rows into out (sized) and says whether they match its checksum.
    bool read_particles(std::uint64_t k, Snapshot& out) const;
    // Reads row k of a dataset of `values` floats of `bytes` each (4 or 8) into out as doubles,
    // adding the stored bytes to `sum`; false if HDF5 cannot read it.
    bool read_values(hid_t dataset, std::size_t bytes, std::uint64_t k, std::size_t values, double* out,
                     FrameChecksum& sum) const;

    std::filesystem::path path_;
    h5::Handle file_, position_, velocity_, spin_;                          // spin_ invalid: no spins stored
    std::size_t position_bytes_ = 8, velocity_bytes_ = 8, spin_bytes_ = 8;  // bytes per stored value
    std::size_t n_ = 0;
    int format_ = 0;  // +format: which checksum (frame_checksum.hpp)
    std::uint64_t frames_ = 0, recorded_ = 0;
    Snapshot layout_;  // box, walls, species; no particles
    std::vector<std::uint32_t> species_of_;
    std::vector<double> time_, walls_;
    std::vector<std::int64_t> collisions_, steps_;
    std::vector<std::uint64_t> checksums_;
    double every_ = 0.0;
    std::string run_file_json_, creator_;
    std::vector<double> alpha_;
    std::vector<std::string> warnings_;
    mutable std::vector<double> row_;
    mutable std::vector<float> row32_;
    mutable Snapshot probe_;  // frames read to check them
};

}  // namespace vg::app
