#pragma once
// Writes snapshots of a World into an H5MD trajectory (layout and crash safety: h5md_layout.hpp).
// Frames are gathered in memory and written, then flushed, a batch at a time: about 4 MiB of
// frames (at most 1024, at least 1), or whatever has gathered once a second of wall time has passed
// since the last hand-over. Per-frame HDF5 calls cost ~0.3 ms, which at N = 500 is 20x the cost of
// the data.
//
// A batch is written by a thread of the writer's own, so the simulation only copies each frame
// into the batch (~1 us at N = 500): the checksums, HDF5 and the kernel's copy into the page cache
// (~12 us a frame at N = 500, most of it the kernel's; README "Trajectories", Cost) run beside it.
// One batch is gathered while the one before is written; a hand-over waits for that write, so
// memory stays two batches whatever the length of the run. A killed run loses the frames of the
// batch being gathered and of the one being written (at most ~2 s of work); what was flushed
// before stays readable. HDF5 is Debian's thread-safe build, and only this thread writes the file
// between the constructor and finish().

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <exception>
#include <filesystem>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "app/run_file/run_file.hpp"
#include "app/trajectory/h5.hpp"
#include "app/trajectory/h5md_layout.hpp"
#include "engine/snapshot.hpp"

namespace vg::app {

struct TrajectoryMetadata {
    std::string run_file_json;  // the run file after defaults (to_json)
    double every = 0.0;         // simulated time between frames
    std::vector<double> alpha;  // resolved pair restitutions (WorldDef::alpha)
    // The float type of position, velocity and spin (output.trajectory_precision).
    TrajectoryPrecision precision = TrajectoryPrecision::Single;
    // False: no spin dataset (smooth disks whose spins are all zero and stay so); append() then
    // refuses a frame with a spinning disk.
    bool spin = true;
};

class TrajectoryWriter {
  public:
    // Creates `final_path` + ".partial" (which must not exist) with the layout and the metadata;
    // `first` gives the box, walls, species and N. Throws h5::TrajectoryError.
    // `frames_per_write` 0 = the batch above; K > 0: every K frames, and append() returns only once
    // they are flushed (1: every frame is on disk when append() returns; tests).
    TrajectoryWriter(std::filesystem::path final_path, const Snapshot& first, const TrajectoryMetadata& meta,
                     std::size_t frames_per_write = 0);
    // Continues the trajectory of a checkpoint (`vibrogas resume`): opens `final_path` + ".partial",
    // or the finished `final_path` (renamed back to .partial), keeps its first `frames` frames (a run
    // that went on past the checkpoint wrote more: they are cut) and appends from there, in the
    // file's precision and with its spins or without (as its datasets are). Throws
    // h5::TrajectoryError if the file is missing, holds another N or fewer frames.
    struct Continue {};
    TrajectoryWriter(Continue, std::filesystem::path final_path, std::size_t n, std::uint64_t frames);
    // Writes the gathered frames now and waits for the writer thread, so the file on disk holds
    // frames() frames (a checkpoint).
    void flush() { hand_over(true); }
    // Closes the file, leaving the .partial name, unless finish() was called.
    ~TrajectoryWriter();
    TrajectoryWriter(const TrajectoryWriter&) = delete;
    TrajectoryWriter& operator=(const TrajectoryWriter&) = delete;

    // Appends frame number frames() (step = that number); written with its batch. Throws
    // h5::TrajectoryError when an earlier batch could not be written.
    void append(const Snapshot& s);
    std::uint64_t frames() const { return frames_; }
    TrajectoryPrecision precision() const {
        return single_ ? TrajectoryPrecision::Single : TrajectoryPrecision::Double;
    }
    bool stores_spin() const { return spin_.valid(); }

    // Closes the file and renames it onto the final name (replacing an earlier trajectory).
    void finish();

    const std::filesystem::path& partial_path() const { return partial_; }
    const std::filesystem::path& final_path() const { return final_; }

  private:
    std::filesystem::path final_, partial_;
    std::size_t n_ = 0;
    std::uint64_t frames_ = 0;
    bool single_ = true;          // particle data as float32 (else float64)
    int format_ = h5md::kFormat;  // +format of the file: which checksum (frame_checksum.hpp)
    // spin_ is not valid when the file stores no spins.
    h5::Handle file_, position_, velocity_, spin_, walls_, collisions_, checksum_, time_, step_;

    // One per-particle dataset's rows for a whole batch (sized once), in the file's float type:
    // f32 or f64 is used.
    struct Rows {
        std::vector<float> f32;
        std::vector<double> f64;
    };
    // Frames in row order.
    struct Batch {
        Rows position, velocity, spin;
        std::vector<double> walls, time;
        std::vector<std::int64_t> collisions, step;
        std::vector<std::uint64_t> checksum;
        std::size_t frames = 0;
    };
    // Frame f's `values` values of `rows` as stored (their bytes are what the checksum covers).
    const void* frame_values(const Rows& rows, std::size_t f, std::size_t values) const;
    void write_rows(hid_t dataset, hsize_t first, hsize_t count, const Rows& rows) const;
    void write_batch(Batch& b);  // on the writer thread: checksums, the rows, then H5Fflush
    void writer_loop();
    // Gives the gathered frames to the writer thread (after the batch before is written); with
    // `wait`, returns once they are flushed. Rethrows the writer thread's error.
    void hand_over(bool wait);
    void stop_thread() noexcept;
    void start_writer_thread();

    Batch gathering_, writing_;
    std::size_t batch_frames_ = 1;
    bool wait_for_writes_ = false;
    std::uint64_t written_ = 0;  // frames on disk (writer thread)
    std::chrono::steady_clock::time_point last_hand_over_;
    bool finished_ = false;

    std::mutex mutex_;
    std::condition_variable cv_;
    bool busy_ = false;  // writing_ holds frames not yet flushed
    bool stop_ = false;
    std::exception_ptr error_;  // the writer thread's failure
    std::thread thread_;
};

}  // namespace vg::app
