#include "render/draw/frame_layout.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

namespace vg::render {
namespace {

// Lengths of a 1280x720 frame (ui scale 1), in pixels.
constexpr double kFontPx = 13.0;
constexpr double kHeaderPx = 20.0;      // a one-line header
constexpr double kHeaderLinePx = 15.0;  // each further header line
constexpr double kMargin = 8.0;
constexpr double kAxisPx = 44.0;       // left of a panel or the box: its height tick labels
constexpr double kBottomPx = 44.0;     // below the box: wall band, width-axis ticks and labels, its caption
constexpr double kColourBarPx = 86.0;  // bar, ticks, labels
constexpr double kBarGap = 12.0;       // box to colour bar, panels to the distribution column
constexpr double kProfileGap = 14.0;
constexpr double kMinProfileW = 64.0;  // a profile panel narrower than this is not drawn
constexpr double kMinOthersW = 160.0;  // the distribution column, at least
constexpr double kMinPanelH = 60.0;    // the least data height of a panel below the box
constexpr double kWallPx = 8.0;
constexpr double kMinBoxRoom = 48.0;  // least room (px) for the box beside the labels, else box alone
constexpr double kPairGap = 24.0;     // between two boxes (renderer.hpp kPairGapPx)
constexpr double kBoxOnlyWallPx = 4.0, kBoxOnlyMargin = 2.0;  // wall bands and side margins, box alone

struct Candidate {
    PanelArrangement arrangement = PanelArrangement::None;
    double scale = 0.0;  // the box's pixels per box unit; 0 = does not fit
    std::size_t profiles = 0, others = 0;
};

// Everything common to the arrangements, at the spec's ui scale.
struct Frame {
    const FrameSpec& spec;
    double u, fs;
    double top, avail_h, left, bar, right_edge, box_h;
    double title_px() const { return fs + 8 * u; }       // a panel's title row above it
    double under_px() const { return 2 * fs + 12 * u; }  // its tick labels and x label below
    double panel_block(double data_h) const { return title_px() + data_h + under_px(); }
    // The least data height of a row of panels under the box: a fifth of the frame, so a wide
    // frame keeps its distributions in a column rather than squash them under the box.
    double row_h(double least) const { return std::max(least * u, 0.2 * spec.height); }
    double legend_px() const { return 2 * (fs + u) + 4 * u; }  // a two-entry legend under a panel
    // Widest box that leaves `room` px right of the colour bar; per box.
    double box_width_for(double room_right) const {
        const double group = right_edge - room_right - left - kBarGap * u - bar;
        return (group - kPairGap * (spec.boxes - 1)) / spec.boxes;
    }
    double profiles_min_w(std::size_t n) const {
        return n == 0
                   ? 0.0
                   : static_cast<double>(n) * kMinProfileW * u + static_cast<double>(n - 1) * kProfileGap * u;
    }
    double fit(double w, double h) const {
        if (!(w >= kMinBoxRoom) || !(h >= kMinBoxRoom)) return 0.0;
        return std::min(w / spec.lx, h / box_h);
    }
    // The box must be worth looking at: its longer side at least a quarter of the frame's shorter one.
    bool useful(double scale) const {
        const double side = scale * std::max(spec.lx, box_h);
        return scale > 0 && side >= std::max(kMinBoxRoom, 0.25 * std::min(spec.width, spec.height));
    }
};

Candidate side(const Frame& f, std::size_t np, std::size_t no) {
    const double others_w = no == 0   ? 0.0
                            : np == 0 ? kMinOthersW * f.u + kAxisPx * f.u
                                      : std::max<double>(kMinOthersW * f.u, 0.22 * f.spec.width);
    const double column = no > 0 ? others_w + kBarGap * f.u : 0.0;
    // The distributions stacked in the height the box row has.
    if (no > 0 && static_cast<double>(no) * f.panel_block(kMinPanelH * f.u) > f.avail_h + f.under_px())
        return {};
    return {PanelArrangement::Side, f.fit(f.box_width_for(column + f.profiles_min_w(np)), f.avail_h), np, no};
}

Candidate others_below(const Frame& f, std::size_t np, std::size_t no) {
    if (np == 0 || no == 0) return {};
    const double h = f.avail_h - f.panel_block(f.row_h(kMinPanelH));
    return {PanelArrangement::OthersBelow, f.fit(f.box_width_for(f.profiles_min_w(np)), h), np, no};
}

Candidate panels_below(const Frame& f, std::size_t np, std::size_t no) {
    if (np + no == 0) return {};
    const double rows = (np > 0 ? f.panel_block(100 * f.u) + f.legend_px() : 0.0) +
                        (no > 0 ? f.panel_block(kMinPanelH * f.u) : 0.0);
    return {PanelArrangement::PanelsBelow, f.fit(f.box_width_for(0.0), f.avail_h - rows), np, no};
}

// `n` panels side by side in [x0, x1], each with its own tick labels (kAxisPx) on its left, data
// rows [y0, y1].
std::vector<PixelRect> row_of(std::size_t n, double x0, double x1, double y0, double y1, double u) {
    std::vector<PixelRect> out;
    const double gap = kAxisPx * u + 8 * u;
    const double w = (x1 - x0 - kAxisPx * u - gap * static_cast<double>(n - 1)) / static_cast<double>(n);
    for (std::size_t k = 0; k < n; ++k) {
        const double a = x0 + kAxisPx * u + static_cast<double>(k) * (w + gap);
        out.push_back({std::round(static_cast<float>(a)), std::round(static_cast<float>(y0)),
                       std::round(static_cast<float>(a + w)), std::round(static_cast<float>(y1))});
    }
    return out;
}

}  // namespace

float ui_scale_for(int width, int height) {
    const double k = std::min(width / 1280.0, height / 720.0) + 0.25;
    return static_cast<float>(std::max(1.0, std::floor(k)));
}

FrameLayout lay_out_frame(const FrameSpec& spec) {
    FrameLayout out;
    const double u = std::max(1.0f, spec.ui_scale);
    auto px = [](double v) { return static_cast<float>(v); };
    out.ui_scale = px(u);
    out.font_px = px(kFontPx * u);
    out.profile_gap = px(kProfileGap * u);
    out.header_line_px = px(kHeaderLinePx * u);
    out.header_top = px(4.0 * u);
    out.margin = px(kMargin * u);
    out.tick_spacing_px = px(50.0 * u);

    BoxLayout& b = out.box;
    b.lx = spec.lx;
    b.y_min = spec.y_min;
    b.y_max = spec.y_max;
    b.frame_height = spec.height;
    b.wall_px = kWallPx * u;
    const double lx = std::max(spec.lx, 1e-9), box_h = std::max(spec.y_max - spec.y_min, 1e-9);
    const double header =
        spec.header_lines > 0 ? u * (kHeaderPx + kHeaderLinePx * (spec.header_lines - 1)) : 0.0;
    FrameSpec fixed = spec;
    fixed.lx = lx;
    fixed.boxes = std::max(1, spec.boxes);
    const double top = header + kMargin * u + b.wall_px;
    const Frame f{fixed,
                  u,
                  kFontPx * u,
                  top,
                  spec.height - top - b.wall_px - kBottomPx * u,
                  kAxisPx * u,
                  spec.colour_bar ? kColourBarPx * u : kMargin * u,
                  spec.width - kMargin * u,
                  box_h};

    // The best arrangement that shows every panel, else without the distributions, then without
    // the profiles, then none.
    Candidate best;
    const std::size_t np = spec.profiles, no = spec.others;
    const std::pair<std::size_t, std::size_t> tries[] = {{np, no}, {np, 0}, {0, no}};
    for (const auto& [p, o] : tries) {
        if (p + o == 0) continue;
        for (const Candidate& c : {side(f, p, o), others_below(f, p, o), panels_below(f, p, o)}) {
            // Ties (within 3%) go to the earlier arrangement: Side, OthersBelow, PanelsBelow.
            if (f.useful(c.scale) && c.scale > best.scale * 1.03) best = c;
        }
        if (best.scale > 0) break;
    }
    if (best.scale == 0) best = {PanelArrangement::None, f.fit(f.box_width_for(0.0), f.avail_h), 0, 0};
    if (best.scale == 0) {
        // A frame too small for the labels (e.g. a 64x64 thumbnail, or 4000x64) gets the box alone,
        // fitted and centred, rather than a refusal: someone asking for a tiny picture wants the gas.
        b.box_only = true;
        b.wall_px = kBoxOnlyWallPx;
        const double boxes = std::max(1, spec.boxes);
        const double fit_w =
                         std::max(1.0, (spec.width - 2.0 * kBoxOnlyMargin - kPairGap * (boxes - 1)) / boxes),
                     room_h = std::max(1.0, spec.height - 2.0 * b.wall_px);
        b.scale = std::min(room_h / box_h, fit_w / lx);
        b.left = std::floor(0.5 * (spec.width - boxes * b.scale * lx - kPairGap * (boxes - 1)));
        b.top = std::floor(0.5 * (spec.height - b.scale * box_h));
        return out;
    }
    out.arrangement = best.arrangement;
    b.scale = best.scale;
    b.left = f.left;
    b.top = std::floor(f.top);
    const double group = fixed.boxes * b.scale * lx + kPairGap * (fixed.boxes - 1);
    const double box_bottom = b.top + b.scale * box_h;
    if (best.arrangement == PanelArrangement::None) {
        // No panels: the box and its colour bar in the middle of the frame's free area.
        const double used = f.left + group + kBarGap * u + f.bar;
        b.left = std::floor(f.left + std::max(0.0, 0.5 * (spec.width - used)));
        b.top = std::floor(f.top + std::max(0.0, 0.5 * (f.avail_h - b.scale * box_h)));
    }
    const double bar_x = b.left + group + kBarGap * u;
    out.colour_bar_x = static_cast<float>(bar_x);
    out.colour_bar_w = spec.colour_bar ? px(kColourBarPx * u) : 0.0f;
    const double cursor = bar_x + f.bar;  // first free column right of the colour bar
    const double by0 = b.top, by1 = b.top + b.scale * box_h;
    const double below_box = box_bottom + b.wall_px + kBottomPx * u;  // first row under the box row
    const double bottom = spec.height - kMargin * u;
    const double caption_rows = std::clamp(spec.others_caption_rows, 0, 2);

    auto profile_row = [&](double x0, double x1) {
        const auto n = static_cast<double>(best.profiles);
        const double w = (x1 - x0 - kProfileGap * u * (n - 1)) / n;
        for (std::size_t k = 0; k < best.profiles; ++k) {
            const double a = std::round(x0 + static_cast<double>(k) * (w + kProfileGap * u));
            out.profiles.push_back({static_cast<float>(a), static_cast<float>(by0),
                                    std::round(static_cast<float>(a + w)), static_cast<float>(by1)});
        }
    };
    switch (best.arrangement) {
        case PanelArrangement::None:
            break;
        case PanelArrangement::Side: {
            double x1 = f.right_edge;
            if (best.others > 0) {
                const double w = best.profiles == 0 ? f.right_edge - cursor - kBarGap * u
                                                    : std::max<double>(kMinOthersW * u, 0.22 * spec.width);
                const double x0 = f.right_edge - w + kAxisPx * u;
                x1 = f.right_edge - w - kBarGap * u;
                // Stacked from the box's top to the frame's bottom, a title row above each but the first.
                const double h = (spec.height - kBottomPx * u - by0) / static_cast<double>(best.others);
                for (std::size_t k = 0; k < best.others; ++k) {
                    const double y0 = by0 + static_cast<double>(k) * h + (k > 0 ? f.title_px() : 0.0);
                    const double y1 = by0 + static_cast<double>(k + 1) * h - f.under_px();
                    out.others.push_back(
                        {std::round(static_cast<float>(x0)), std::round(static_cast<float>(y0)),
                         static_cast<float>(f.right_edge), std::round(static_cast<float>(y1))});
                }
            }
            if (best.profiles > 0) profile_row(cursor, x1);
            break;
        }
        case PanelArrangement::OthersBelow: {
            profile_row(cursor, f.right_edge);
            out.others =
                row_of(best.others, kMargin * u, f.right_edge,
                       below_box + f.title_px() + caption_rows * kHeaderLinePx * u, bottom - f.under_px(), u);
            break;
        }
        case PanelArrangement::PanelsBelow: {
            // The rows share the height under the box, the profiles' row a little more.
            const double room = bottom - below_box;
            const double wp = best.profiles > 0 ? 1.2 : 0.0, wo = best.others > 0 ? 1.0 : 0.0;
            const double hp = room * wp / (wp + wo);
            if (best.profiles > 0) {
                // Room under them for a legend too narrow for their corner (P_yy's).
                out.profiles = row_of(best.profiles, kMargin * u, f.right_edge, below_box + f.title_px(),
                                      below_box + hp - f.under_px() - f.legend_px(), u);
                out.profile_tick_labels = true;
            }
            if (best.others > 0)
                out.others = row_of(best.others, kMargin * u, f.right_edge,
                                    below_box + hp + f.title_px() + caption_rows * kHeaderLinePx * u,
                                    bottom - f.under_px(), u);
            break;
        }
    }
    return out;
}

}  // namespace vg::render
