#include "app/compare/compare_plots.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>

#include "app/cli_errors.hpp"
#include "app/output_files.hpp"
#include "render/draw/figure.hpp"
#include "render/gl/gl_context.hpp"
#include "render/output/png_io.hpp"

namespace vg::app::compare {
namespace {

namespace fs = std::filesystem;

constexpr int kWidth = 900, kHeight = 640;
constexpr std::uint32_t kGuide = 0x999999;

const Table* find_table(const RunFolder& r, const std::string& file) {
    for (const Table& t : r.tables)
        if (t.file == file) return &t;
    return nullptr;
}

const Column* find_column(const Table* t, const std::string& name) {
    if (t == nullptr) return nullptr;
    for (const Column& c : t->columns)
        if (c.name == name) return &c;
    return nullptr;
}

std::string label_of(const RunFolder& r) {
    const std::string name = r.path.filename().string();
    return name.empty() ? r.path.parent_path().filename().string() : name;
}

render::Figure figure_of(const std::vector<RunFolder>& runs, const RunComparison& c, const std::string& file,
                         const std::string& column, const std::vector<const QuantityComparison*>& against) {
    const bool profile = file == "profiles.csv";
    const Table* ref = find_table(runs[0], file);
    render::Figure f;
    char buf[256];
    double worst_p = 1.0, worst_z = 0.0, at = 0.0;
    for (const QuantityComparison* q : against) {
        if (q->deviation.p_value <= worst_p) {
            worst_p = q->deviation.p_value;
            worst_z = q->deviation.max_abs_z;
            at = q->at;
        }
    }
    std::snprintf(buf, sizeof buf, "%s: %s    max |z| = %.3g at %s = %.4g, p = %.3g (threshold %.3g)",
                  file.c_str(), column.c_str(), worst_z, ref->x_name.c_str(), at, worst_p, c.threshold);
    f.title = buf;

    render::FigurePanel values;
    values.weight = 2.0f;
    values.plot.x.label = profile ? "height y" : ref->x_name;
    values.plot.y.label = column;
    if (!profile) {
        values.plot.y.scale = render::AxisScale::Log;
        if (file == "distributions/alpha1d_tail.csv") values.plot.x.scale = render::AxisScale::Log;
    }
    for (std::size_t r = 0; r < runs.size(); ++r) {
        const Table* t = find_table(runs[r], file);
        const Column* col = find_column(t, column);
        if (col == nullptr) continue;
        render::Series s;
        s.label = label_of(runs[r]);
        s.colour = render::series_colour(r);
        s.x = ref->x;  // the reference's grid: runs of other box heights are compared slice by slice
        s.y = col->value;
        s.y_err = col->error;
        for (double& e : s.y_err) e *= c.settings.error_scale;
        s.markers = true;
        values.plot.series.push_back(std::move(s));
    }
    f.panels.push_back(std::move(values));

    render::FigurePanel zs;
    zs.plot.x.label = values.plot.x.label;
    zs.plot.x.scale = f.panels[0].plot.x.scale;
    zs.plot.y.label = "z = (run - " + label_of(runs[0]) + ") / combined error";
    double zmax = c.settings.tolerance_sigmas;
    for (const QuantityComparison* q : against) {
        render::Series s;
        s.colour = render::series_colour(q->against);
        s.x = ref->x;
        s.y = q->deviation.z;
        for (double z : s.y)
            if (std::isfinite(z)) zmax = std::max(zmax, std::fabs(z));
        s.markers = true;
        zs.plot.series.push_back(std::move(s));
    }
    zmax = std::min(zmax * 1.1, 1e6);
    zs.plot.y.min = -zmax;
    zs.plot.y.max = zmax;
    // The tolerance (+-) and zero, across the panel.
    const double x0 = ref->x.front(), x1 = ref->x.back();
    for (double level : {-c.settings.tolerance_sigmas, 0.0, c.settings.tolerance_sigmas}) {
        render::Series g;
        g.colour = kGuide;
        g.x = {x0, x1};
        g.y = {level, level};
        zs.plot.series.insert(zs.plot.series.begin(), std::move(g));
    }
    f.panels.push_back(std::move(zs));
    return f;
}

}  // namespace

std::size_t write_compare_plots(const std::vector<RunFolder>& runs, const RunComparison& c,
                                const std::string& dir) {
    // Group the comparisons of each column (one per run against the reference), in table order.
    std::vector<std::pair<std::string, std::string>> order;
    std::map<std::pair<std::string, std::string>, std::vector<const QuantityComparison*>> groups;
    for (const QuantityComparison& q : c.quantities) {
        if (q.kind == QuantityKind::Scalar) continue;
        const auto key = std::make_pair(q.file, q.column);
        if (!groups.count(key)) order.push_back(key);
        groups[key].push_back(&q);
    }
    if (order.empty()) return 0;
    std::unique_ptr<render::GlContext> context;
    try {
        context = render::create_osmesa_context();
        render::activate(*context);
    } catch (const render::RenderUnavailable& e) {
        throw UsageError(std::string("no offscreen renderer for the plots (use --no-plots): ") + e.what());
    }
    render::FigureRenderer figures(kWidth, kHeight);
    render::Image image;
    std::size_t written = 0;
    for (const auto& key : order) {
        const auto& [file, column] = key;
        const fs::path folder = fs::path(dir) / fs::path(file).stem();
        if (written == 0 || !fs::is_directory(folder)) require_writable_dir(folder, "plots");
        figures.render(figure_of(runs, c, file, column, groups[key]), image);
        render::write_png((folder / (column + ".png")).string(), image);
        ++written;
    }
    return written;
}

}  // namespace vg::app::compare
