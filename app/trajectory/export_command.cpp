// `vibrogas export TRAJ --xyz FILE [--every K] [--from T] [--to T]`: a stored trajectory as extended
// XYZ for OVITO or ASE (format: xyz_export.hpp). FILE is written under a temporary name beside it
// and renamed when complete, so an interrupted export leaves the earlier FILE (or none).
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>

#include "app/cli_errors.hpp"
#include "app/commands.hpp"
#include "app/trajectory/trajectory_reader.hpp"
#include "app/trajectory/xyz_export.hpp"

namespace vg::app {

namespace {

namespace fs = std::filesystem;

struct ExportOptions {
    std::string trajectory;
    std::string xyz;
    std::uint64_t every = 1;
    std::optional<double> from, to;
};

int run_export(const ExportOptions& o) {
    if (o.every < 1) throw UsageError("--every must be 1 or more frames");
    if (o.from && !std::isfinite(*o.from)) throw UsageError("--from must be a time");
    if (o.to && !std::isfinite(*o.to)) throw UsageError("--to must be a time");
    if (o.from && o.to && *o.to < *o.from) throw UsageError("--to is before --from");
    const fs::path out = fs::absolute(o.xyz);
    if (fs::is_directory(out)) throw UsageError("--xyz " + o.xyz + " is a folder; give a file name");
    if (!fs::is_directory(out.parent_path()))
        throw UsageError("--xyz " + o.xyz + ": folder " + out.parent_path().string() + " does not exist");

    std::unique_ptr<TrajectoryReader> reader;
    try {
        reader = std::make_unique<TrajectoryReader>(o.trajectory);
    } catch (const h5::TrajectoryError& e) {
        throw UsageError(e.what());
    }
    for (const std::string& w : reader->warnings()) std::cerr << "vibrogas export: warning: " << w << '\n';

    std::ostringstream name;
    name << '.' << out.filename().string() << ".tmp." << ::getpid();
    const fs::path tmp = out.parent_path() / name.str();
    std::uint64_t frames = 0;
    try {
        std::ofstream file(tmp, std::ios::binary | std::ios::trunc);
        if (!file) throw UsageError("cannot write " + tmp.string());
        XyzSelection selection{o.every, o.from, o.to};
        frames = write_xyz(*reader, selection, file);
        file.flush();
        if (!file) throw std::runtime_error("error while writing " + tmp.string() + " (disk full?)");
    } catch (...) {
        std::error_code ec;
        fs::remove(tmp, ec);
        throw;
    }
    if (frames == 0) {
        std::error_code ec;
        fs::remove(tmp, ec);
        std::ostringstream m;
        m << "no frame of " << o.trajectory << " (t = " << reader->times().front() << " .. "
          << reader->times().back() << ") is in the --from/--to range; nothing written";
        throw UsageError(m.str());
    }
    std::error_code ec;
    fs::rename(tmp, out, ec);
    if (ec) {
        fs::remove(tmp, ec);
        throw std::runtime_error("cannot rename " + tmp.string() + " to " + out.string());
    }
    std::cout << "vibrogas export: " << frames << " frames of " << reader->size() << " disks to " << o.xyz
              << '\n';
    return kExitOk;
}

}  // namespace

void add_export_command(CLI::App& cli, int& exit_code) {
    auto opts = std::make_shared<ExportOptions>();
    CLI::App* sub = cli.add_subcommand(
        "export", "Write a stored trajectory (DIR/trajectory.h5) as extended XYZ for OVITO or ASE");
    sub->add_option("trajectory", opts->trajectory, "trajectory file, e.g. out/default/trajectory.h5")
        ->required();
    sub->add_option("--xyz", opts->xyz, "extended XYZ file to write")->required();
    sub->add_option("--every", opts->every, "write every K-th stored frame (default 1: all)");
    sub->add_option("--from", opts->from, "first simulated time to write (default: the first frame)");
    sub->add_option("--to", opts->to, "last simulated time to write (default: the last frame)");
    sub->callback([opts, &exit_code] { exit_code = run_export(*opts); });
}

}  // namespace vg::app
