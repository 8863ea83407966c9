#include "app/trajectory/trajectory_recorder.hpp"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>

#include "app/cli_errors.hpp"
#include "app/trajectory/h5md_layout.hpp"
#include "app/trajectory/trajectory_reader.hpp"

namespace vg::app {

namespace fs = std::filesystem;

namespace {

// The trajectory's metadata for `run`: spins are left out when every pair is smooth (alpha_t = -1,
// whose collisions keep spins as they are: engine/kernels/collision_law.hpp) and every disk's spin
// is zero in `now` (they then stay zero).
TrajectoryMetadata metadata(const RunFile& run, double every, const World& world, const Snapshot& now) {
    TrajectoryMetadata meta;
    meta.run_file_json = to_json(run).dump(2);
    meta.every = every;
    meta.alpha = world.definition().alpha;
    meta.precision = run.output.trajectory_precision;
    const auto& alpha_t = world.definition().alpha_t;
    const bool smooth = std::all_of(alpha_t.begin(), alpha_t.end(), [](double a) { return a == -1.0; });
    meta.spin = !smooth || std::any_of(now.omega.begin(), now.omega.end(), [](double w) { return w != 0.0; });
    return meta;
}

}  // namespace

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
    writer_ = std::make_unique<TrajectoryWriter>(out_dir / kTrajectoryFile, snap_,
                                                 metadata(run, every, world, snap_));
    writer_->append(snap_);
}

TrajectoryRecorder::TrajectoryRecorder(const fs::path& out_dir, double every, const RunFile& run,
                                       World& world, std::uint64_t frames)
    : every_(every) {
    const fs::path final_path = out_dir / kTrajectoryFile;
    const fs::path partial = final_path.string() + h5md::kPartialSuffix;
    try {
        writer_ = std::make_unique<TrajectoryWriter>(TrajectoryWriter::Continue{}, final_path, world.size(),
                                                     frames);
        return;
    } catch (const h5::TrajectoryError&) {
        std::error_code ec;
        if (!fs::exists(partial, ec)) throw;  // missing, or the finished file unusable: nothing to copy
    }
    const fs::path old = out_dir / (std::string(kTrajectoryFile) + ".before-resume");
    std::error_code ec;
    fs::rename(partial, old, ec);
    if (ec) throw h5::TrajectoryError("cannot rename " + partial.string() + ": " + ec.message());
    const TrajectoryReader reader(old);
    if (reader.frames() < frames || reader.size() != world.size())
        throw h5::TrajectoryError(old.string() + " holds fewer frames than the checkpoint's " +
                                  std::to_string(frames) + ", or another N: it cannot be continued");
    world.fill_snapshot(snap_);
    // As the old file was: its precision, its spins or none (the run file and the world say the same).
    TrajectoryMetadata meta = metadata(run, every, world, snap_);
    meta.precision = reader.precision();
    meta.spin = reader.has_spin();
    writer_ = std::make_unique<TrajectoryWriter>(final_path, snap_, meta);
    Snapshot frame;
    for (std::uint64_t k = 0; k < frames; ++k) {
        reader.read_frame(k, frame);
        writer_->append(frame);
    }
    writer_->flush();
    fs::remove(old, ec);
}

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
