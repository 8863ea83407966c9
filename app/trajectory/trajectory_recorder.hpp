#pragma once
// `--trajectory-every DT` for `run` and `render`: frame k of DIR/trajectory.h5 is the World at
// simulated time k * DT, from t = 0 to the end of the run.
//
// The recorder stops the clock at each frame time on the way to wherever the command advances
// (World::advance_to(a) then advance_to(b) processes exactly the events of advance_to(b), pinned by
// tests/engine/world_test.cpp), so recording changes neither the trajectory nor any result.

#include <filesystem>
#include <memory>
#include <optional>

#include "app/interruptible_advance.hpp"
#include "app/run_file/run_file.hpp"
#include "app/trajectory/trajectory_writer.hpp"
#include "engine/world.hpp"

namespace vg::app {

inline constexpr const char* kTrajectoryFile = "trajectory.h5";

// UsageError unless `every` is a positive, finite time giving at most 10^9 frames up to t_end,
// or if DIR/trajectory.h5.partial is in the way (a killed run's frames are never overwritten).
void check_trajectory_request(double every, double t_end, const std::filesystem::path& out_dir);

class TrajectoryRecorder {
  public:
    // Creates out_dir/trajectory.h5.partial and records frame 0 of `world`, which must be at t = 0.
    TrajectoryRecorder(const std::filesystem::path& out_dir, double every, const RunFile& run, World& world);

    // Continues a checkpoint's trajectory after its `frames` frames: in place (TrajectoryWriter::
    // Continue) when the file was closed (a stop), else, when HDF5 will not reopen it for writing (a
    // killed run's .partial stays marked open), by copying its first `frames` frames into a new
    // .partial (the old file is kept as trajectory.h5.before-resume until the copy is complete).
    TrajectoryRecorder(const std::filesystem::path& out_dir, double every, const RunFile& run, World& world,
                       std::uint64_t frames);
    // The frames so far on disk (before a checkpoint records frames()).
    void flush() { writer_->flush(); }

    // Advances `world` to t through `advance`, writing every frame due at or before t. False if a
    // stop was requested first (as InterruptibleAdvance::to).
    bool advance(InterruptibleAdvance& advance, World& world, double t);

    // Closes the file and gives it its final name; the frames written so far are all complete.
    void finish() { writer_->finish(); }
    std::uint64_t frames() const { return writer_->frames(); }
    const std::filesystem::path& path() const { return writer_->final_path(); }

  private:
    double next_time() const { return static_cast<double>(writer_->frames()) * every_; }
    double every_;
    std::unique_ptr<TrajectoryWriter> writer_;
    Snapshot snap_;
};

// Advances through the recorder when there is one, else straight through `advance`.
inline bool advance_recording(std::optional<TrajectoryRecorder>& recorder, InterruptibleAdvance& advance,
                              World& world, double t) {
    return recorder ? recorder->advance(advance, world, t) : advance.to(world, t);
}

}  // namespace vg::app
