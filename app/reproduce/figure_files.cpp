#include "app/reproduce/figure_files.hpp"

#include <cmath>
#include <cstdio>

#include "app/cli_errors.hpp"
#include "app/number_format.hpp"

#ifdef VIBROGAS_HAS_RENDER
#include "render/gl/gl_context.hpp"
#include "render/output/png_io.hpp"
#endif

namespace vg::app::reproduce {

std::string figure_csv(const render::Figure& figure) {
    std::string out = "panel,panel_title,series,x_label,x,y_label,y,y_err\n";
    for (std::size_t p = 0; p < figure.panels.size(); ++p) {
        const render::PlotData& plot = figure.panels[p].plot;
        for (const render::Series& s : plot.series) {
            for (std::size_t i = 0; i < s.x.size() && i < s.y.size(); ++i) {
                out += std::to_string(p + 1) + ',' + csv_field(plot.title) + ',' + csv_field(s.label) + ',' +
                       csv_field(plot.x.label) + ',' + csv_number(s.x[i]) + ',' + csv_field(plot.y.label) +
                       ',' + csv_number(s.y[i]) + ',' + (i < s.y_err.size() ? csv_number(s.y_err[i]) : "") +
                       '\n';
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
