#include "app/compare/trajectory_compare.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <memory>

#include "app/cli_errors.hpp"
#include "app/compare/trajectory_comparison.hpp"
#include "app/number_format.hpp"
#include "app/output_files.hpp"
#include "app/trajectory/trajectory_reader.hpp"

#ifdef VIBROGAS_HAS_RENDER
#include "render/draw/renderer.hpp"
#include "render/gl/gl_context.hpp"
#include "render/output/png_io.hpp"
#endif

namespace vg::app {
namespace {

namespace fs = std::filesystem;
using compare::FrameComparison;

TrajectoryReader open_trajectory(const std::string& path) {
    std::error_code ec;
    if (!fs::is_regular_file(path, ec)) throw UsageError("trajectory " + path + " does not exist");
    try {
        TrajectoryReader reader(path);
        for (const std::string& w : reader.warnings())
            std::cerr << "vibrogas compare: warning: " << w << '\n';
        return reader;
    } catch (const h5::TrajectoryError& e) {
        throw UsageError(e.what());
    }
}

#ifdef VIBROGAS_HAS_RENDER

// The folder and file name (two runs' files are often both called trajectory.h5).
std::string short_name(const std::string& path) {
    const fs::path p(path);
    const std::string folder = p.parent_path().filename().string();
    return folder.empty() ? p.filename().string() : folder + "/" + p.filename().string();
}

// One panel's size: the box, its header and colour bar (no plots).
constexpr int kPanelWidth = 800, kPanelHeight = 760;

// A red ring of `radius` pixels around (cx, cy) in panel `panel` (0 left, 1 right) of `image`.
void draw_ring(render::Image& image, int panel, double cx, double cy, double radius) {
    const int x0 = panel * kPanelWidth;
    const int r = static_cast<int>(std::ceil(radius)) + 2;
    for (int y = static_cast<int>(cy) - r; y <= static_cast<int>(cy) + r; ++y) {
        for (int x = static_cast<int>(cx) - r; x <= static_cast<int>(cx) + r; ++x) {
            if (x < 0 || x >= kPanelWidth || y < 0 || y >= image.height) continue;
            if (std::abs(std::hypot(x + 0.5 - cx, y + 0.5 - cy) - radius) > 1.25) continue;
            std::uint8_t* p = image.at(x0 + x, y);
            p[0] = 230, p[1] = 30, p[2] = 30, p[3] = 255;
        }
    }
}

// A and B rendered alike, side by side, with the most displaced disk circled in both.
void write_side_by_side(const std::string& path, const Snapshot& a, const Snapshot& b,
                        const FrameComparison& c, const std::string& name_a, const std::string& name_b) {
    std::unique_ptr<render::GlContext> context;
    try {
        context = render::create_context(render::GlBackend::OsMesa);
        render::activate(*context);
    } catch (const render::RenderUnavailable& e) {
        throw UsageError(std::string("no offscreen renderer for the picture: ") + e.what());
    }
    render::RendererOptions options;
    options.width = kPanelWidth;
    options.height = kPanelHeight;
    render::Renderer renderer(options);
    render::Image out;
    out.resize(2 * kPanelWidth, kPanelHeight);
    const std::pair<const Snapshot*, std::string> panels[] = {{&a, "A: " + name_a}, {&b, "B: " + name_b}};
    auto info = [](const std::string& parameters) {
        render::FrameInfo i;
        i.parameters = parameters;  // as `render TRAJ.h5`: no rate (no collisions stored), no unit
        return i;
    };
    for (int k = 0; k < 2; ++k) {
        render::Image image;
        renderer.render(*panels[k].first, info(panels[k].second), render::PlotPanels{}, image);
        for (int y = 0; y < kPanelHeight; ++y)
            std::copy_n(image.at(0, y), 4 * kPanelWidth, out.at(k * kPanelWidth, y));
        if (c.displacement.value > 0) {
            const render::BoxLayout& box = renderer.box_layout();
            const Snapshot& s = *panels[k].first;
            const std::size_t i = c.displacement.disk;
            const double radius = 0.5 * s.species[s.species_of[i]].diameter * box.scale;
            draw_ring(out, k, box.pixel_x(s.position[i].x), box.pixel_row(s.position[i].y),
                      std::max(radius + 5.0, 9.0));
        }
    }
    for (int y = 0; y < kPanelHeight; ++y) {  // a thin grey line between the panels
        std::uint8_t* p = out.at(kPanelWidth, y);
        p[0] = p[1] = p[2] = 128, p[3] = 255;
    }
    render::write_png(path, out, 6);
}

#endif

void print_comparison(std::ostream& out, std::uint64_t frame, const FrameComparison& c, bool agree,
                      double tolerance, const TrajectoryReader& a, const TrajectoryReader& b) {
    out << "vibrogas compare: frame " << frame << " (t = " << significant(c.time_a, 10);
    if (c.time_b != c.time_a) out << " in A, " << significant(c.time_b, 10) << " in B";
    out << "): "
        << (agree ? (c.identical ? "IDENTICAL (bit for bit)" : "agree within the tolerance") : "DIFFER")
        << '\n';
    out << "  disks differing (any bit of position, velocity or spin): " << c.disks_differing << " of "
        << c.disks << '\n';
    // "(disk i)" only where there is a difference to point at.
    auto which = [](const compare::LargestDifference& d) {
        return d.value > 0 ? " (disk " + std::to_string(d.disk) + ")" : std::string();
    };
    out << "  largest displacement: " << significant(c.displacement.value, 6) << " diameters"
        << which(c.displacement) << ", rms " << significant(c.rms_displacement, 6)
        << " (minimum image across periodic sides)\n";
    out << "  largest velocity difference: " << significant(c.velocity.value, 6) << which(c.velocity)
        << ", largest spin difference: " << significant(c.spin.value, 6) << which(c.spin) << '\n';
    out << "  walls differ by " << significant(c.walls, 6)
        << "; pair collisions since t = 0: " << c.collisions_a << " in A, " << c.collisions_b << " in B"
        << (c.same_species ? "" : "; disks of different species") << '\n';
    if (tolerance > 0)
        out << "  tolerance: " << significant(tolerance, 6) << " (displacement, velocity, spin, walls)\n";
    const std::uint64_t common = std::min(a.frames(), b.frames());
    if (const std::string why = compare::checksums_incomparable(a, b); !why.empty()) {
        out << "  stored checksums: not comparable (" << why << ")\n";
    } else if (const auto k = compare::first_differing_frame(a, b)) {
        out << "  stored checksums: " << (*k > 0 ? "frames 0.." + std::to_string(*k - 1) + " agree; " : "")
            << "first frame that differs: " << *k << " (t = " << significant(a.times()[*k], 10) << ")\n";
    } else {
        out << "  stored checksums: all " << common << " frames both hold agree\n";
    }
    if (a.frames() != b.frames()) out << "  frames: " << a.frames() << " in A, " << b.frames() << " in B\n";
}

}  // namespace

int compare_trajectories(const CompareOptions& o) {
    if (o.inputs.size() != 2)
        throw UsageError("compare takes exactly two trajectories, got " + std::to_string(o.inputs.size()));
    if (o.fraction || o.error_scale != 1.0 || o.with_chi2 || !o.plots)
        throw UsageError("--fraction, --error-scale, --with-chi2 and --no-plots are not for trajectories");
    const double tolerance = o.tolerance.value_or(0.0);
    if (!(tolerance >= 0) || !std::isfinite(tolerance))
        throw UsageError("--tolerance for trajectories is a distance >= 0 (0: bit for bit), got " +
                         std::to_string(tolerance));
    const TrajectoryReader a = open_trajectory(o.inputs[0]), b = open_trajectory(o.inputs[1]);
    if (const std::string problem = compare::comparability_problem(a, b); !problem.empty())
        throw UsageError(o.inputs[0] + " and " + o.inputs[1] + ": " + problem);
    const std::uint64_t common = std::min(a.frames(), b.frames());
    const std::uint64_t frame = o.frame.value_or(common - 1);
    for (int k = 0; k < 2; ++k) {
        const TrajectoryReader& r = k == 0 ? a : b;
        if (frame >= r.frames()) {
            throw UsageError("--frame " + std::to_string(frame) + " is beyond " + o.inputs[k] +
                             ", which holds " + std::to_string(r.frames()) + " complete frames (0.." +
                             std::to_string(r.frames() - 1) + ")");
        }
    }
    const Snapshot fa = a.frame(frame), fb = b.frame(frame);
    const FrameComparison c = compare::compare_frames(fa, fb);
    const bool agree = compare::frames_agree(c, tolerance);
    require_writable_dir(o.out, "compare output");
    print_comparison(std::cout, frame, c, agree, tolerance, a, b);
#ifdef VIBROGAS_HAS_RENDER
    const std::string picture = (fs::path(o.out) / ("frame_" + std::to_string(frame) + ".png")).string();
    write_side_by_side(picture, fa, fb, c, short_name(o.inputs[0]), short_name(o.inputs[1]));
    std::cout << "  picture (A left, B right"
              << (c.displacement.value > 0 ? "; the most displaced disk circled" : "") << "): " << picture
              << '\n';
#else
    std::cout << "  (no picture: this vibrogas was built without the renderer)\n";
#endif
    return agree ? kExitOk : kExitRunFailed;
}

}  // namespace vg::app
