#pragma once
// Small builders of plot series for the paper's figures (app/reproduce/figures_*.cpp).

#include <string>
#include <vector>

#include "app/reproduce/claims.hpp"
#include "app/reproduce/registry.hpp"
#include "app/reproduce/study_data.hpp"
#include "render/draw/plot.hpp"

namespace vg::app::reproduce {

// A profile as markers with error bars (colour 0: the palette's next).
render::Series profile_series(const Profile& p, const std::string& label, std::uint32_t colour = 0,
                              bool markers = true);
// A table column against the table's x, with error bars; empty series when the column is absent.
render::Series column_series(const ResultTable& t, const std::string& name, const std::string& label,
                             std::uint32_t colour = 0);
// A reference curve (no markers, dashed when asked).
render::Series curve(std::vector<double> x, std::vector<double> y, const std::string& label,
                     std::uint32_t colour, bool dashed = false);
// Keeps the points with x in [lo, hi] (and their errors).
render::Series clip_x(render::Series s, double lo, double hi);

// A plot with the paper's axes.
render::PlotData plot(const std::string& title, const std::string& x_label, const std::string& y_label,
                      render::AxisScale x_scale = render::AxisScale::Linear,
                      render::AxisScale y_scale = render::AxisScale::Linear);

// A claim with the paper's statement.
Claim stated(Claim c, std::string statement);
// A study of `preset` swept over `vary`, 4 replicas (3 with --quick).
Study study_of(const std::string& name, const std::string& preset, std::vector<std::string> vary);
// How heterogeneous a density profile is: mid-cell (0.4-0.6 L) over wall-layer (outer 0.1 L)
// density, with its error.
MeanError heterogeneity(const Profile& rho);
// The table `file` of a point, or std::runtime_error naming it.
const ResultTable& need(const PointData& p, const std::string& file);

inline constexpr std::uint32_t kBlack = 0x202020, kGrey = 0x888888;
// The categorical palette by index (fixed values, so the figure code needs no renderer call).
std::uint32_t colour(std::size_t k);

}  // namespace vg::app::reproduce
