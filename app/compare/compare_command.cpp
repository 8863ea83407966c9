// `vibrogas compare`: the command line, and which comparison the inputs ask for.
#include "app/compare/compare_command.hpp"

#include <cmath>
#include <filesystem>
#include <iostream>
#include <memory>

#include "app/cli_errors.hpp"
#include "app/commands.hpp"
#include "app/compare/compare_report.hpp"
#include "app/compare/run_comparison.hpp"
#include "app/compare/run_folder.hpp"
#include "app/compare/trajectory_compare.hpp"
#include "app/output_files.hpp"
#include "app/trajectory/trajectory_reader.hpp"

#ifdef VIBROGAS_HAS_RENDER
#include "app/compare/compare_plots.hpp"
#include "render/output/image_diff.hpp"
#include "render/output/png_io.hpp"
#endif

namespace vg::app {
namespace {

namespace fs = std::filesystem;

bool is_png_name(const std::string& s) {
    const std::string ext = fs::path(s).extension().string();
    return ext == ".png" || ext == ".PNG";
}

int compare_images(const CompareOptions& o) {
    if (o.inputs.size() != 2)
        throw UsageError("compare takes exactly two images, got " + std::to_string(o.inputs.size()));
    if (o.error_scale != 1.0 || !o.plots)
        throw UsageError("--error-scale and --no-plots are for run folders, not images");
    const double tol = o.tolerance.value_or(2.0);
    if (!(tol >= 0 && tol <= 255) || tol != std::floor(tol))
        throw UsageError("--tolerance for images is a whole number of levels 0..255 per channel, got " +
                         std::to_string(tol));
    const double fraction = o.fraction.value_or(1e-3);
    if (!(fraction >= 0 && fraction <= 1))
        throw UsageError("--fraction must be 0..1 (the share of pixels allowed beyond the tolerance)");
#ifdef VIBROGAS_HAS_RENDER
    std::vector<render::Image> images;
    for (const std::string& path : o.inputs) {
        std::error_code ec;
        if (!fs::is_regular_file(path, ec)) throw UsageError("image " + path + " does not exist");
        try {
            images.push_back(render::read_png(path));
        } catch (const std::exception& e) {
            throw UsageError(std::string(e.what()) + " (give 8-bit RGB or RGBA PNG files)");
        }
    }
    render::ImageDiff d;
    try {
        d = render::compare_images(images[0], images[1], {static_cast<int>(tol), fraction});
    } catch (const std::invalid_argument& e) {
        throw UsageError(o.inputs[0] + " and " + o.inputs[1] + ": " + e.what());
    }
    require_writable_dir(o.out, "compare output");
    const std::string heatmap = (fs::path(o.out) / "diff.png").string();
    render::write_png(heatmap, d.heatmap);
    std::cout << "vibrogas compare: " << (d.matches ? "match" : "DIFFER") << ": " << d.differing << " of "
              << d.pixels << " pixels (" << 100.0 * d.fraction << "%) differ by more than " << tol
              << " in a channel (allowed " << 100.0 * fraction << "%); largest difference " << d.worst
              << "\n  heatmap (red: beyond the tolerance, grey: within): " << heatmap << '\n';
    return d.matches ? kExitOk : kExitRunFailed;
#else
    throw UsageError(
        "this vibrogas was built without the renderer (VIBROGAS_BUILD_RENDER=OFF): it cannot read PNGs");
#endif
}

int compare_run_folders(const CompareOptions& o) {
    if (o.fraction) throw UsageError("--fraction is for images, not run folders");
    if (o.inputs.size() < 2) throw UsageError("compare needs at least two run folders");
    std::vector<compare::RunFolder> runs;
    for (const std::string& path : o.inputs) runs.push_back(compare::read_run_folder(path));
    compare::CompareSettings settings;
    settings.tolerance_sigmas = o.tolerance.value_or(3.0);
    settings.error_scale = o.error_scale;
    settings.with_chi2 = o.with_chi2;
    const compare::RunComparison c = compare::compare_runs(runs, settings);
    require_writable_dir(o.out, "compare output");
    write_json((fs::path(o.out) / "compare.json").string(), compare::report_json(c));
    compare::print_report(c, std::cout, o.rows);
    std::cout << "  written: " << (fs::path(o.out) / "compare.json").string();
#ifdef VIBROGAS_HAS_RENDER
    if (o.plots) {
        const std::size_t n = compare::write_compare_plots(runs, c, (fs::path(o.out) / "plots").string());
        std::cout << ", " << n << " plots in " << (fs::path(o.out) / "plots").string();
    }
#endif
    std::cout << '\n';
    return c.differ ? kExitRunFailed : kExitOk;
}

}  // namespace

int run_compare(const CompareOptions& o) {
    if (o.inputs.empty())
        throw UsageError("compare needs two run folders, two PNG images or two trajectories");
    std::size_t pngs = 0, trajectories = 0;
    for (const std::string& s : o.inputs) {
        pngs += is_png_name(s) ? 1 : 0;
        trajectories += is_trajectory_path(s) ? 1 : 0;
    }
    if (trajectories == o.inputs.size()) return compare_trajectories(o);
    if (o.frame) throw UsageError("--frame is for trajectories (.h5), not run folders or images");
    if (pngs == o.inputs.size()) return compare_images(o);
    if (pngs > 0 || trajectories > 0)
        throw UsageError("compare takes run folders, PNG images or trajectories, not a mix of them");
    return compare_run_folders(o);
}

void add_compare_command(CLI::App& cli, int& exit_code) {
    auto opts = std::make_shared<CompareOptions>();
    CLI::App* sub = cli.add_subcommand(
        "compare",
        "Compare run folders (measurements within their errors?), two PNG images (the same picture?) or two "
        "trajectories (the same disks at frame K?)");
    sub->footer(
        "Runs: every profile column, distribution column and summary scalar with an error is compared\n"
        "with the first run's, point by point: z = (b - a) / sqrt(ea^2 + eb^2), errors x --error-scale.\n"
        "A comparison's p-value is 1 - (1 - p_min)^n over its n points (p of |z| under Student t with\n"
        "Welch-Satterthwaite dof for profile and summary errors and tick-sampled velocity tables,\n"
        "blocks - 1 each; normal for the per-collision tables alpha1d*, beta). --with-chi2 uses\n"
        "min(1, 2 min(p, p_chi2)) instead (chi-square of the points, corrected for neighbour correlation).\n"
        "The runs differ when a p-value is below 1 - (1 - L)^(1/M), L = P(|N(0,1)| > tolerance) (3 sigma:\n"
        "0.0027) and M the number of comparisons: false alarms happen at most at rate L. Empty slices\n"
        "(nan) are skipped. Writes DIR/compare.json and DIR/plots/<table>/<column>.png.\n"
        "Images: a pixel differs when a channel differs by more than --tolerance levels (default 2);\n"
        "they match when at most --fraction of the pixels differ (default 0.001). Writes DIR/diff.png.\n"
        "Trajectories (TRAJ_A.h5 TRAJ_B.h5, or .h5.partial): frame --frame K (default: the last both hold)\n"
        "disk by disk: disks differing, largest displacement (minimum image across periodic sides),\n"
        "velocity and spin differences, walls, collisions, and the first frame whose stored checksum\n"
        "differs. They agree when frame K is the same bit for bit, or with --tolerance D when every\n"
        "difference is at most D. Writes DIR/frame_K.png: A left, B right, the most displaced disk circled.\n"
        "Two runs of the same run file, seed and build agree bit for bit. Same N and box required.\n"
        "Exit status: 0 agree/match, 1 differ, 2 bad input.");
    sub->add_option("inputs", opts->inputs,
                    "run folders (the first is the reference), two .png files or two trajectories (.h5)")
        ->required();
    sub->add_option("--out", opts->out, "folder for compare.json, plots, diff.png, frame_K.png")
        ->capture_default_str();
    sub->add_option("--tolerance", opts->tolerance,
                    "runs: sigmas, family-wise (default 3); images: levels per channel (default 2); "
                    "trajectories: largest difference allowed (default 0: bit for bit)");
    sub->add_option("--frame", opts->frame,
                    "trajectories: the frame compared, 0 = t = 0 (default: the last frame both hold)");
    sub->add_option("--fraction", opts->fraction,
                    "images: allowed fraction of differing pixels (default 0.001)");
    sub->add_option("--error-scale", opts->error_scale,
                    "runs: multiply every error bar by this (>= 1; block errors of short runs run low)")
        ->capture_default_str();
    sub->add_flag("--with-chi2", opts->with_chi2,
                  "runs: the chi-square over each quantity's points joins the verdict (with --error-scale)");
    sub->add_flag("--no-plots{false}", opts->plots, "runs: skip the PNG overlays");
    sub->add_option("--rows", opts->rows,
                    "runs: rows per section (profiles, distributions, scalars) of the table")
        ->capture_default_str();
    sub->callback([opts, &exit_code] { exit_code = run_compare(*opts); });
}

}  // namespace vg::app
