#pragma once
// Where everything goes in a frame: the header's room, the box (or two side by side), the colour
// bar, the profile panels and the distribution panels, as pixel rectangles. Pure arithmetic (no
// GL, no font), so the layout of an 8192 px frame is checked without drawing one.
//
// Sizes follow the frame: every length of a 1280x720 frame (13 px text, 44 px for the height axis,
// 86 px for the colour bar...) is multiplied by ui_scale_for(width, height), a whole number so the
// pixel font stays crisp. Three arrangements are tried and the one with the largest box that
// shows every panel is kept:
//   Side         box | colour bar | profiles | distributions stacked in a column (landscape);
//   OthersBelow  box | colour bar | profiles, the distributions in a row under them (e.g. 4:3);
//   PanelsBelow  box | colour bar, then a row of profiles and a row of distributions (portrait).
// Profiles share the box's heights: beside the box they also share its tick labels; below it
// they carry their own. When no arrangement leaves the box a useful size the distributions, then
// the profiles, are dropped; without panels the box and its colour bar are centred in the frame.

#include <cstddef>
#include <vector>

#include "render/draw/layout.hpp"

namespace vg::render {

// What a frame holds, in the terms the layout needs.
struct FrameSpec {
    int width = 1280, height = 720;  // the frame less the explorer's panel strip
    int header_lines = 1;            // 0 = no header
    bool colour_bar = true;
    int boxes = 1;                              // boxes side by side (the explorer's compare mode)
    double lx = 1.0, y_min = 0.0, y_max = 1.0;  // the (first) box, box units
    std::size_t profiles = 0, others = 0;       // plot panels
    float ui_scale = 1.0f;                      // ui_scale_for(frame width, frame height)
    // Text rows kept free above a row of distributions under the box (their shared caption).
    int others_caption_rows = 0;
};

enum class PanelArrangement { None, Side, OthersBelow, PanelsBelow };

struct FrameLayout {
    float ui_scale = 1.0f;      // lengths of a 1280x720 frame times this
    float font_px = 13.0f;      // text size
    BoxLayout box;              // the first box (BoxLayout::box_only: nothing else fits)
    float colour_bar_x = 0.0f;  // left edge of the colour bar column
    float colour_bar_w = 0.0f;  // its width (bar, ticks, labels); 0 = none
    PanelArrangement arrangement = PanelArrangement::None;
    std::vector<PixelRect> profiles;   // data rectangles of the profile panels drawn (may be fewer)
    std::vector<PixelRect> others;     // of the distribution panels drawn
    bool profile_tick_labels = false;  // profiles carry their own height tick labels (below the box)
    float profile_gap = 14.0f;         // between profile panels
    float header_line_px = 15.0f;      // header line pitch; header text starts at header_top
    float header_top = 4.0f;
    float margin = 8.0f;
    // The height axis: a tick every this many pixels at most (50 at scale 1).
    float tick_spacing_px = 50.0f;
};

// 1 up to about 1600x900, then the whole number nearest below min(w / 1280, h / 720) + 0.25:
// 2 at 2560x1440, 3 at 3840x2160, 6 at 8192x4608.
float ui_scale_for(int width, int height);

// Lays a frame out (see the top of this file). Pixel columns and rows from the top-left corner.
FrameLayout lay_out_frame(const FrameSpec& spec);

}  // namespace vg::render
