#pragma once
// Writes snapshots of a World into an H5MD trajectory (layout and crash safety: h5md_layout.hpp).
// Frames are gathered in memory and written, then flushed, a batch at a time: about 1 MiB of
// frames (at most 256, at least 1), or whatever has gathered once a second of wall time has passed
// since the last write. Per-frame HDF5 calls cost ~0.3 ms, which at N = 500 is 20x the cost of the
// data. A killed run loses the frames of the batch it was gathering (at most ~1 s of work).
// Memory use is one batch whatever the length of the run.

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "app/trajectory/h5.hpp"
#include "engine/snapshot.hpp"

namespace vg::app {

struct TrajectoryMetadata {
    std::string run_file_json;  // the run file after defaults (to_json)
    double every = 0.0;         // simulated time between frames
    std::vector<double> alpha;  // resolved pair restitutions (WorldDef::alpha)
};

class TrajectoryWriter {
  public:
    // Creates `final_path` + ".partial" (which must not exist) with the layout and the metadata;
    // `first` gives the box, walls, species and N. Throws h5::TrajectoryError.
    // `frames_per_write` 0 = the batch above; 1 writes and flushes every frame (tests).
    TrajectoryWriter(std::filesystem::path final_path, const Snapshot& first, const TrajectoryMetadata& meta,
                     std::size_t frames_per_write = 0);
    // Continues the trajectory of a checkpoint (`vibrogas resume`): opens `final_path` + ".partial",
    // or the finished `final_path` (renamed back to .partial), keeps its first `frames` frames (a run
    // that went on past the checkpoint wrote more: they are cut) and appends from there. Throws
    // h5::TrajectoryError if the file is missing, holds another N or fewer frames.
    struct Continue {};
    TrajectoryWriter(Continue, std::filesystem::path final_path, std::size_t n, std::uint64_t frames);
    // Writes the gathered frames now, so the file on disk holds frames() frames (a checkpoint).
    void flush() { write_batch(); }
    // Closes the file, leaving the .partial name, unless finish() was called.
    ~TrajectoryWriter();
    TrajectoryWriter(const TrajectoryWriter&) = delete;
    TrajectoryWriter& operator=(const TrajectoryWriter&) = delete;

    // Appends frame number frames() (step = that number); written with its batch.
    void append(const Snapshot& s);
    std::uint64_t frames() const { return frames_; }

    // Closes the file and renames it onto the final name (replacing an earlier trajectory).
    void finish();

    const std::filesystem::path& partial_path() const { return partial_; }
    const std::filesystem::path& final_path() const { return final_; }

  private:
    std::filesystem::path final_, partial_;
    std::size_t n_ = 0;
    std::uint64_t frames_ = 0;
    h5::Handle file_, position_, velocity_, spin_, walls_, collisions_, checksum_, time_, step_;
    void write_batch();  // the gathered frames, then H5Fflush

    struct Batch {
        std::vector<double> position, velocity, spin, walls, time;
        std::vector<std::int64_t> collisions, step;
        std::vector<std::uint64_t> checksum;
        std::size_t frames = 0;
    } batch_;
    std::size_t batch_frames_ = 1;
    std::uint64_t written_ = 0;  // frames on disk
    std::chrono::steady_clock::time_point last_write_;
    bool finished_ = false;
};

}  // namespace vg::app
