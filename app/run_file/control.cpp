// Reading the run-control tables of a run file: [steady], [average], [observables], [output].
#include <filesystem>

#include "app/run_file/parts.hpp"

namespace vg::app::reading {
namespace {

// out/<run file name without .toml>: the folder each preset names, so runs of different files do
// not write into one folder.
std::string default_output_dir(const std::string& run_file) {
    const std::string stem = std::filesystem::path(run_file).stem().string();
    return stem.empty() ? std::string("out") : "out/" + stem;
}

void read_steady(const TableReader& root, RunFile& run) {
    const TableReader r = root.sub("steady");
    r.only({"window_time", "window_collisions", "min_collisions", "windows", "tolerance", "min_time",
            "max_time"});
    auto& s = run.steady;
    r.read("window_time", s.window_time);
    r.read("window_collisions", s.window_collisions);
    r.read("min_collisions", s.min_collisions);
    r.read("windows", s.windows);
    r.read("tolerance", s.tolerance);
    r.read("min_time", s.min_time);
    r.read("max_time", s.max_time);
    r.require(s.window_time >= 0.0, "window_time", "must be >= 0 (0 = derived)");
    r.require(s.window_collisions > 0.0 && s.window_collisions <= 1e9, "window_collisions",
              "must be in (0, 1e9] collisions per disk");
    r.require(s.min_collisions >= 0.0 && s.min_collisions <= s.window_collisions, "min_collisions",
              "must be in [0, steady.window_collisions]");
    r.require(s.windows >= 1 && s.windows <= 1000, "windows", "must be in [1, 1000]");
    r.require(s.tolerance > 0.0 && s.tolerance < 1.0, "tolerance", "must be in (0, 1)");
    r.require(s.min_time >= 0.0, "min_time", "must be >= 0");
    r.require(s.max_time >= 0.0, "max_time", "must be >= 0 (0 = 50 windows)");
}

void read_average(const TableReader& root, RunFile& run) {
    const TableReader r = root.sub("average");
    r.only({"time", "collisions", "sample_interval", "blocks"});
    auto& a = run.average;
    r.read("time", a.time);
    r.read("collisions", a.collisions);
    r.read("sample_interval", a.sample_interval);
    r.read("blocks", a.blocks);
    r.require(a.time >= 0.0, "time", "must be >= 0");
    r.require(a.sample_interval >= 0.0, "sample_interval", "must be >= 0 (0 = derived)");
    r.require(a.blocks >= 2 && a.blocks <= 10000, "blocks", "must be in [2, 10000]");
    if (a.time == 0.0 && a.collisions == 0) a.time = kDefaultAverageTime;
}

void read_observables(const TableReader& root, RunFile& run) {
    const TableReader r = root.sub("observables");
    r.only({"bins", "mid_cell", "bulk", "flatness", "fit_window", "cy_slices", "cx_slices", "pdf_bins",
            "pdf_range", "gx", "gx_halfwidth", "alpha1d_range", "tail_range", "beta_range"});
    auto& o = run.observables;
    r.read("bins", o.bins);
    r.read("mid_cell", o.mid_cell);
    r.read("bulk", o.bulk);
    r.read("flatness", o.flatness);
    r.read("fit_window", o.fit_window);
    r.read("cy_slices", o.cy_slices);
    r.read("cx_slices", o.cx_slices);
    r.read("pdf_bins", o.pdf_bins);
    r.read("pdf_range", o.pdf_range);
    r.read("gx", o.gx);
    r.read("gx_halfwidth", o.gx_halfwidth);
    r.read("alpha1d_range", o.alpha1d_range);
    r.read("tail_range", o.tail_range);
    r.read("beta_range", o.beta_range);
    r.require(o.bins >= 1 && o.bins <= 100000, "bins", "must be in [1, 100000]");
    auto unit = [](std::pair<double, double> p) { return p.first >= 0.0 && p.second <= 1.0; };
    r.require(unit(o.mid_cell), "mid_cell", "must lie within [0, 1] (units of L)");
    r.require(unit(o.bulk), "bulk", "must lie within [0, 1] (units of L)");
    r.require(unit(o.flatness), "flatness", "must lie within [0, 1] (units of L)");
    r.require(unit(o.fit_window), "fit_window", "must lie within [0, 1] (units of L)");
    r.require(o.cy_slices >= 1 && o.cy_slices <= 1000, "cy_slices", "must be in [1, 1000]");
    r.require(o.cx_slices >= 1 && o.cx_slices <= 1000, "cx_slices", "must be in [1, 1000]");
    r.require(o.pdf_bins >= 2 && o.pdf_bins <= 100000, "pdf_bins", "must be in [2, 100000]");
    r.require(o.pdf_range > 0.0, "pdf_range", "must be > 0");
    for (double g : o.gx) r.require(g > 0.0, "gx", "windows must be > 0");
    r.require(o.gx_halfwidth > 0.0 && o.gx_halfwidth < 1.0, "gx_halfwidth", "must be in (0, 1)");
    r.require(o.tail_range.first >= 1.0, "tail_range", "the tail starts at alpha_1d >= 1");
    r.require(o.beta_range.first >= 0.0, "beta_range", "beta is >= 0");
}

void read_output(const TableReader& root, RunFile& run) {
    const TableReader r = root.sub("output");
    r.only({"dir", "progress", "progress_interval", "trajectory_precision"});
    run.output.dir = default_output_dir(run.path);
    r.read("dir", run.output.dir);
    read_choice(r, "progress", "progress mode", kProgressModes, run.output.progress);
    r.read("progress_interval", run.output.progress_interval);
    read_choice(r, "trajectory_precision", "trajectory precision", kTrajectoryPrecisions,
                run.output.trajectory_precision);
    r.require(run.output.progress_interval > 0.0, "progress_interval", "must be > 0");
    r.require(!run.output.dir.empty(), "dir", "must not be empty");
}

}  // namespace

void read_run_control(const TableReader& root, RunFile& run) {
    read_steady(root, run);
    read_average(root, run);
    read_observables(root, run);
    read_output(root, run);
}

}  // namespace vg::app::reading
