#pragma once
// Internal: the plot widget on a Dear ImGui draw list (implot is not packaged in Debian).
// Immediate mode: everything is rebuilt each frame from PlotData; no widget state is kept.

#include <imgui.h>

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "render/draw/layout.hpp"  // PixelRect
#include "render/draw/plot.hpp"

namespace vg::render {

struct PlotLayout {
    PixelRect data;                                    // the area inside the axes
    bool y_tick_labels = true;                         // false when the y axis is shared with a neighbour
    std::optional<std::pair<double, double>> y_range;  // forces the y range (shared height axis)
    std::optional<std::vector<double>> y_ticks;        // forces the y grid (the box's height ticks)
    // Pixel columns the x tick labels and the x label must stay in (panels side by side): tick
    // labels are shifted inside, and an x label wider than the room is wrapped at spaces onto up
    // to x_label_lines lines. Unset: centred under the panel, one line, clipped to the panel.
    std::optional<std::pair<float, float>> x_label_room;
    int x_label_lines = 1;
    float bottom = 1e9f;  // lowest pixel row labels and a legend below the panel may use
    // Lengths (tick marks, gaps, line widths, pixels per tick) are those of a 1280x720 frame times
    // this: the frame's ui scale (frame_layout.hpp), which the font size already carries.
    float ui_scale = 1.0f;
};

// Draws frame, grid, ticks, tick labels, axis labels, title, series and legend. Labels go outside
// `layout.data`: x tick labels and x label below it, y tick labels left of it, title and y label above.
// Tick labels are as many as keep clear of each other (at least three where they fit, else in
// units of a power of ten, else two); text that does not fit its room is cut with "...". Points
// beyond an axis end, fixed or autoscaled, are marked by triangles at that edge. The legend (two
// or more labelled series) goes in the corner of the data area that covers the fewest data
// (top right first), or, in a panel too narrow for it, under the x label inside x_label_room;
// dashed series have dashed swatches.
PlotDrawn draw_plot(ImDrawList& list, ImFont* font, float font_size, const PlotData& plot,
                    const PlotLayout& layout);

// `s` in the ink colour, placed so that the point (align_x, align_y) of its extent (0 = left/top,
// 1 = right/bottom) lands on `at`, rounded to whole pixels. Returns where it went.
PixelRect draw_text(ImDrawList& list, ImFont* font, float size, ImVec2 at, const std::string& s,
                    float align_x, float align_y);

}  // namespace vg::render
