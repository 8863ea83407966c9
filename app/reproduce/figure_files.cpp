#include "app/reproduce/figure_files.hpp"

#include <cmath>
#include <cstdio>

#include "app/cli_errors.hpp"

#ifdef VIBROGAS_HAS_RENDER
#include "render/gl/gl_context.hpp"
#include "render/output/png_io.hpp"
#endif

namespace vg::app::reproduce {
namespace {

std::string field(const std::string& s) {
    if (s.find_first_of(",\"\n") == std::string::npos) return s;
    std::string q = "\"";
    for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
    return q + "\"";
}

std::string number(double v) {
    if (std::isnan(v)) return "nan";
    if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.10g", v);
    return buf;
}

}  // namespace

std::string figure_csv(const render::Figure& figure) {
    std::string out = "panel,panel_title,series,x_label,x,y_label,y,y_err\n";
    for (std::size_t p = 0; p < figure.panels.size(); ++p) {
        const render::PlotData& plot = figure.panels[p].plot;
        for (const render::Series& s : plot.series) {
            for (std::size_t i = 0; i < s.x.size() && i < s.y.size(); ++i) {
                out += std::to_string(p + 1) + ',' + field(plot.title) + ',' + field(s.label) + ',' +
                       field(plot.x.label) + ',' + number(s.x[i]) + ',' + field(plot.y.label) + ',' +
                       number(s.y[i]) + ',' + (i < s.y_err.size() ? number(s.y_err[i]) : "") + '\n';
            }
        }
    }
    return out;
}

#ifdef VIBROGAS_HAS_RENDER
void write_figure_pngs(const std::vector<PlotFile>& plots, const std::filesystem::path& dir) {
    if (plots.empty()) return;
    std::unique_ptr<render::GlContext> context;
    try {
        context = render::create_osmesa_context();
        render::activate(*context);
    } catch (const render::RenderUnavailable& e) {
        throw UsageError(std::string("no offscreen renderer for the figures: ") + e.what());
    }
    render::Image image;
    for (const PlotFile& p : plots) {
        render::FigureRenderer figures(p.width, p.height);
        figures.render(p.figure, image);
        render::write_png((dir / (p.name + ".png")).string(), image);
    }
}
#else
void write_figure_pngs(const std::vector<PlotFile>& plots, const std::filesystem::path&) {
    if (!plots.empty())
        throw UsageError(
            "this vibrogas was built without the renderer (VIBROGAS_BUILD_RENDER=OFF): "
            "the figures' CSV files are written, their PNGs are not");
}
#endif

}  // namespace vg::app::reproduce
