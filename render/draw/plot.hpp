#pragma once
// Generic plot data, independent of the physics and of the drawing library: series of (x, y)
// points with a label, on linear or log axes. The renderer draws these with its own ImDrawList
// widget (plot.cpp); obs_plots.hpp turns the observables into them.

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "render/draw/layout.hpp"  // PixelRect

namespace vg::render {

enum class AxisScale { Linear, Log };

struct Axis {
    std::string label;
    AxisScale scale = AxisScale::Linear;
    std::optional<double> min, max;  // unset = from the data
};

struct Series {
    std::string label;         // legend entry; empty = not in the legend
    std::vector<double> x, y;  // same length; non-finite points (and <= 0 on a log axis) break the line
    std::uint32_t colour = 0;  // 0xRRGGBB; 0 = next colour of the categorical palette
    bool line = true;
    bool markers = false;
    bool dashed = false;        // e.g. a reference curve (the Gaussian)
    std::vector<double> y_err;  // empty, or the same length as y: vertical error bars y +- y_err
    // How much each point rests on (e.g. the particle samples in its slice): empty, or the same
    // length as x. An autoscaled axis leaves out the points that carry little weight and marks
    // them at its edge when they fall off it (axis_scale.hpp); empty = every point alike.
    std::vector<double> weight = {};
    // A model curve drawn for comparison (the Gaussian), not data: never marked off scale.
    bool reference = false;
};

struct PlotData {
    std::string title;
    Axis x, y;
    std::vector<Series> series;
    // What the panel averages over, e.g. "t = 2000..2030, 300 samples" or "final profiles of run
    // DIR"; empty = not said (a hand-built panel).
    std::string span = {};
};

// What the frame shows beside the box. Profiles are functions of the height y and share the box's
// y axis (their y axis is the height over the box's drawn range y_min..y_max, with its ticks,
// whatever Axis::min/max say); the others
// (distributions) are stacked in a column of their own.
struct PlotPanels {
    std::vector<PlotData> profiles;
    std::vector<PlotData> others;
    bool empty() const { return profiles.empty() && others.empty(); }
};

// What the plot widget drew of a panel (plot_draw.hpp), for tests of what a reader gets.
struct PlotDrawn {
    // The tick labels drawn on each axis, in order. A profile's y axis is the box's height axis,
    // labelled left of the box: the renderer reports those labels here.
    std::vector<std::string> x_ticks, y_ticks;
    // Where those labels were drawn (in the same order; empty for the y axis of a profile beside
    // the box, whose labels are the box's): no two of one axis overlap.
    std::vector<PixelRect> x_tick_boxes, y_tick_boxes;
    // The title row's text (title and y label) and the span right-aligned on it, the x label's
    // lines, as drawn (x0 == x1: not drawn). None leaves its panel (cut with "..." if need be).
    PixelRect title_box, span_box;
    std::vector<PixelRect> x_label_boxes;
    int off_scale = 0;          // points marked at an axis edge, beyond the axis range (fixed or autoscaled)
    int legend_entries = 0;     // 0 = no legend (a single labelled series, or no room anywhere)
    bool legend_below = false;  // under the x label: the panel was too narrow for it inside
    PixelRect legend_box;       // where the legend went
    int legend_covers = 0;      // data points and line samples under it (the fewest of the corners)
    bool span_shown = false;    // PlotData::span was drawn (on the title row, or the group's caption)
};

// Tick positions for an axis range: "nice" steps (1, 2, 5 x 10^k) for linear axes, decades (and
// 2, 5 within a decade when the range is short) for log axes.
std::vector<double> axis_ticks(double lo, double hi, AxisScale scale, int target_count = 5);
// Which ticks keep their labels when the labels (of these widths, padding included) must fit side
// by side in `room` pixels: every other one is dropped until they fit, down to a single label.
std::vector<std::size_t> fitting_ticks(const std::vector<float>& widths, float room);

// Words of `text` (split at spaces) joined greedily into lines no wider than `room`, by
// `width` (the drawn width of a string); a word wider than the room breaks after its slashes
// when the pieces then fit ("(mv0^2/sigma^2)": "(mv0^2/", "sigma^2)"), else gets a line of its own.
std::vector<std::string> wrap_words(const std::string& text, float room,
                                    const std::function<float(const std::string&)>& width);

// The colour of series k when Series::colour is 0 (categorical palette), as 0xRRGGBB.
std::uint32_t series_colour(std::size_t k);

// Short tick label: "0", "0.5", "1e-3", "2.5", "1e4".
std::string tick_label(double value);

}  // namespace vg::render
