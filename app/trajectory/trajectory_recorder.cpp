#include "app/trajectory/trajectory_recorder.hpp"

#include <cmath>
#include <nlohmann/json.hpp>

#include "app/cli_errors.hpp"
#include "app/trajectory/h5md_layout.hpp"

namespace vg::app {

namespace fs = std::filesystem;

void check_trajectory_request(double every, double t_end, const fs::path& out_dir) {
    if (!(every > 0) || !std::isfinite(every))
        throw UsageError("--trajectory-every must be a positive simulated time, got " +
                         std::to_string(every));
    if (std::isfinite(t_end) && t_end / every > 1e9) {
        throw UsageError("--trajectory-every " + std::to_string(every) +
                         " gives more than 10^9 frames up to t = " + std::to_string(t_end) + "; raise it");
    }
    const fs::path partial = out_dir / (std::string(kTrajectoryFile) + h5md::kPartialSuffix);
    std::error_code ec;
    if (fs::exists(partial, ec)) {
        throw UsageError(
            partial.string() +
            " is left from a run that was killed: move it away (or rename it to keep its frames) "
            "or choose another --out");
    }
}

TrajectoryRecorder::TrajectoryRecorder(const fs::path& out_dir, double every, const RunFile& run,
                                       World& world)
    : every_(every) {
    if (world.time() != 0.0) throw h5::TrajectoryError("a trajectory starts at t = 0");
    world.fill_snapshot(snap_);
    TrajectoryMetadata meta;
    meta.run_file_json = to_json(run).dump(2);
    meta.every = every;
    meta.alpha = world.definition().alpha;
    writer_ = std::make_unique<TrajectoryWriter>(out_dir / kTrajectoryFile, snap_, meta);
    writer_->append(snap_);
}

TrajectoryRecorder::TrajectoryRecorder(const fs::path& out_dir, double every, const World& world,
                                       std::uint64_t frames)
    : every_(every),
      writer_(std::make_unique<TrajectoryWriter>(TrajectoryWriter::Continue{}, out_dir / kTrajectoryFile,
                                                 world.size(), frames)) {}

bool TrajectoryRecorder::advance(InterruptibleAdvance& advance, World& world, double t) {
    // Frame times are k * every, not a running sum, so they do not drift.
    while (next_time() <= t) {
        if (!advance.to(world, next_time())) return false;
        world.fill_snapshot(snap_);
        writer_->append(snap_);
    }
    return advance.to(world, t);
}

}  // namespace vg::app
