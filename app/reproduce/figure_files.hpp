#pragma once
// A figure's files: its data as CSV (every plotted point, one row each, so the numbers behind a
// PNG can be re-plotted with any tool) and the PNG drawn with the project's plot renderer
// (render/draw/figure.hpp, the widget of the live plots and of `vibrogas compare`).

#include <filesystem>
#include <string>

#include "app/reproduce/registry.hpp"

namespace vg::app::reproduce {

// "panel,panel_title,series,x_label,x,y_label,y,y_err": one row per point of every series (y_err
// empty when the series has none).
std::string figure_csv(const render::Figure& figure);

// Draws every plot into DIR/<name>.png with one offscreen context. Throws UsageError when this
// build or machine has no renderer.
void write_figure_pngs(const std::vector<PlotFile>& plots, const std::filesystem::path& dir);

}  // namespace vg::app::reproduce
