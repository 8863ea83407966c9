// One frame: lay_out (header lines, where the box goes), then two GL passes into the frame's
// framebuffer (the box by DiskRenderer::draw, the overlay by ImGuiLayer::end), then the readback.
//
// The GL state rule, which every pass follows: a pass sets all the GL state its draws need (blending,
// scissor, program, vertex array, buffers, textures, the clear colour before a clear) and, before it
// returns, resets what it changed (blending and scissor test off; program, vertex array, buffers and
// textures unbound), so no pass depends on another having run before it; only the target
// (framebuffer and viewport) is bound around the passes, by render().
#include "render/draw/renderer.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <vector>

#include "engine/wall_kind_names.hpp"
#include "render/draw/axis_scale.hpp"
#include "render/draw/disk_renderer.hpp"
#include "render/draw/imgui_layer.hpp"
#include "render/draw/plot_draw.hpp"
#include "render/draw/text_fit.hpp"
#include "render/gl/gl_program.hpp"

namespace vg::render {
namespace {

constexpr int kMaxHeaderLines = 4;  // fields beyond are dropped (a very narrow frame)
constexpr ImU32 kInk = IM_COL32(40, 40, 40, 255);
constexpr float kCaptionDropPx = 26.0f;  // the box's caption, under the wall band and the width axis

// The header's name of a wall kind: the run file's (engine/wall_kind_names.hpp).
std::string wall_name(WallKind k) {
    return name_of(kWallKindNames, k);  // the run file's names: "sawtooth", "thermal", ...
}

// One field of the header. `reserve` (characters) is the width a field that grows during a run
// (time, collisions, rate) is wrapped at, so the header keeps its lines, and the box below them
// stays put, from the first frame (no rate yet) to the end of a long run.
struct HeaderField {
    std::string text;
    std::size_t reserve = 0;
};

const std::string kHeaderGap = "   ";

std::vector<HeaderField> header_fields(const Snapshot& s, const FrameInfo& info) {
    char buf[160];
    std::vector<HeaderField> fields;
    const std::string unit = info.time_unit.empty() ? "" : " " + info.time_unit;
    std::snprintf(buf, sizeof buf, "t = %.2f", s.time);
    fields.push_back({buf + unit, 13 + unit.size()});  // t = 100000.00
    std::snprintf(buf, sizeof buf, "collisions = %llu",
                  static_cast<unsigned long long>(s.counters.collisions));
    fields.push_back({buf, 23});  // 10^10 collisions
    buf[0] = '\0';
    if (info.collision_frequency >= 0)
        std::snprintf(buf, sizeof buf, "%.3g coll/disk/time", info.collision_frequency);
    fields.push_back({buf, 20});  // 0.123 coll/disk/time (collisions per disk per unit time)
    std::snprintf(buf, sizeof buf, "N = %zu", s.size());
    fields.push_back({buf});
    std::snprintf(buf, sizeof buf, "box %.4g x %.4g", s.lx, s.ly);
    fields.push_back({buf});
    fields.push_back({"walls: " + wall_name(s.bottom) + " / " + wall_name(s.top)});
    // The parameters are fields of their own where the caller spaced them like the header.
    for (std::size_t start = 0; start < info.parameters.size();) {
        std::size_t end = info.parameters.find(kHeaderGap, start);
        if (end == std::string::npos) end = info.parameters.size();
        if (end > start) fields.push_back({info.parameters.substr(start, end - start)});
        start = end + kHeaderGap.size();
    }
    return fields;
}

// The header's lines: fields wrapped to the frame (at their reserved widths), at most max_lines
// (the fields beyond are dropped). An empty field (no rate yet) keeps its place but is not drawn.
std::vector<std::string> header_lines(const std::vector<HeaderField>& fields, ImFont* font, float fs,
                                      float room, int max_lines) {
    auto width = [&](const std::string& t) { return font->CalcTextSizeA(fs, 1e9f, 0.0f, t.c_str()).x; };
    std::vector<float> widths;
    for (const HeaderField& f : fields)
        widths.push_back(std::max(width(f.text), width(std::string(f.reserve, '0'))));
    const std::vector<int> line_of = wrap_items(widths, width(kHeaderGap), room);
    std::vector<std::string> lines;
    for (std::size_t k = 0; k < fields.size(); ++k) {
        if (line_of[k] >= max_lines) break;
        if (static_cast<std::size_t>(line_of[k]) >= lines.size()) lines.emplace_back();
        if (fields[k].text.empty()) continue;
        std::string& line = lines[static_cast<std::size_t>(line_of[k])];
        line += (line.empty() ? "" : kHeaderGap) + fields[k].text;
    }
    return lines;
}

}  // namespace

struct Renderer::Impl {
    Framebuffer target;
    DiskRenderer disks;
    std::unique_ptr<DiskRenderer> second_disks;  // the second box of render_pair, made when first needed
    std::unique_ptr<Framebuffer> box_cache;      // the last box pass (RendererOptions::cache_box)
    ImGuiLayer overlay;
    std::vector<Rgba8> colours;
    std::vector<std::uint8_t> outline_only;  // disks drawn as rings (SpeciesTemperature's other species)
    Impl(int w, int h, float font_px) : target(w, h), overlay(font_px) {}
};

std::vector<int> wrap_items(const std::vector<float>& widths, float gap, float room) {
    std::vector<int> line_of;
    int line = 0;
    float used = 0;
    for (float w : widths) {
        if (line_of.empty()) {
            used = w;
        } else if (used + gap + w > room) {
            ++line;
            used = w;
        } else {
            used += gap + w;
        }
        line_of.push_back(line);
    }
    return line_of;
}

FrameSpec frame_spec(const RendererOptions& o, const Snapshot& s, const PlotPanels& plots, int header_lines) {
    FrameSpec f;
    f.width = o.width - o.panel_width;  // the panel's strip on the right is not ours
    f.height = o.height;
    f.header_lines = o.header ? header_lines : 0;
    f.colour_bar = o.colour_bar;
    f.boxes = std::max(1, o.boxes);
    // The whole reach of moving walls, not where they are now: the box does not jump between frames.
    f.lx = s.lx;
    f.y_min = s.y_min();
    f.y_max = s.y_max();
    f.profiles = plots.profiles.size();
    f.others = plots.others.size();
    f.ui_scale = ui_scale_for(o.width, o.height);
    return f;
}

BoxLayout layout_box(const RendererOptions& options, const Snapshot& s, const PlotPanels& plots,
                     int header_lines) {
    return lay_out_frame(frame_spec(options, s, plots, header_lines)).box;
}

BoxLayout zoomed_layout(const BoxLayout& frame, const BoxView& view) {
    if (!(view.zoom > 1.0)) return frame;
    const double z = view.zoom, height = frame.y_max - frame.y_min;
    const double w = frame.lx / z, h = height / z;  // the part in view, box units
    const double x0 = std::clamp(view.cx * frame.lx - 0.5 * w, 0.0, frame.lx - w);
    const double top = std::clamp(frame.y_min + view.cy * height + 0.5 * h, frame.y_min + h, frame.y_max);
    BoxLayout v = frame;
    v.scale = frame.scale * z;
    v.left = frame.left - v.scale * x0;
    v.y_max = top;  // pixel_row(top) = frame.top: the view's top edge is the frame's
    v.y_min = top - h;
    return v;
}

Renderer::Renderer(const RendererOptions& options) : options_(options) {
    if (options.width < kMinFrameSide || options.height < kMinFrameSide || options.width > kMaxFrameSide ||
        options.height > kMaxFrameSide) {
        throw std::invalid_argument("frame size " + std::to_string(options.width) + "x" +
                                    std::to_string(options.height) + " is outside " +
                                    std::to_string(kMinFrameSide) + ".." + std::to_string(kMaxFrameSide) +
                                    " pixels per side");
    }
    impl_ = std::make_unique<Impl>(options.width, options.height,
                                   13.0f * ui_scale_for(options.width, options.height));
}

Renderer::~Renderer() = default;

// --- The overlay's stages: text and plots on the ImGui draw list, around the box drawn by GL.
namespace {

// The draw list, its font, the box's edges in pixels (top-left origin) and the frame's layout.
struct Overlay {
    ImDrawList& list;
    ImFont* font;
    float fs;
    float bx0, by0, bx1, by1;
    const FrameLayout& frame;
    std::vector<PixelRect>* captions = nullptr;  // where group captions were drawn (for tests)
    float u() const { return frame.ui_scale; }
    float width(const std::string& t) const { return font->CalcTextSizeA(fs, 1e9f, 0.0f, t.c_str()).x; }
};

void draw_header(const Overlay& o, const std::vector<std::string>& header) {
    for (std::size_t k = 0; k < header.size(); ++k) {
        o.list.AddText(
            o.font, o.fs,
            ImVec2(o.frame.margin, o.frame.header_top + o.frame.header_line_px * static_cast<float>(k)), kInk,
            header[k].c_str());
    }
}

// Height axis of the box (shared by the profile plots beside it): ticks on the left in units of
// sigma, over every height drawn (below 0 and above ly where sinusoidal walls reach), at least
// three, one at most every tick_spacing_px. Returns the ticks.
std::vector<double> height_ticks(const BoxLayout& box, float pixels, float spacing) {
    return nice_ticks(box.y_min, box.y_max, 3, std::max(3, static_cast<int>(pixels / spacing)), false, false)
        .values;
}

std::vector<double> draw_height_axis(const Overlay& o, const BoxLayout& box, std::vector<PixelRect>& boxes) {
    const std::vector<double> ticks = height_ticks(box, o.by1 - o.by0, o.frame.tick_spacing_px);
    const float u = o.u();
    for (double t : ticks) {
        const float py = std::round(static_cast<float>(box.pixel_row(t))) + 0.5f;
        o.list.AddLine(ImVec2(o.bx0 - 12 * u, py), ImVec2(o.bx0 - 8 * u, py), kInk, u);
        boxes.push_back(
            draw_text(o.list, o.font, o.fs, ImVec2(o.bx0 - 14 * u, py), tick_label(t), 1.0f, 0.5f));
    }
    return ticks;
}

// Width axis of the box: ticks under its bottom wall band in units of sigma, over the x in view
// (`view`; `frame` is the unzoomed box), at least three (two in a box too narrow for three labels
// apart), as many as keep their labels apart. Returns the labels; `boxes` gets where they went.
std::vector<std::string> draw_width_axis(const Overlay& o, const BoxLayout& frame, const BoxLayout& view,
                                         std::vector<PixelRect>* boxes = nullptr) {
    const float u = o.u();
    const double x0 = (frame.left - view.left) / view.scale, x1 = x0 + frame.width_px() / view.scale;
    const float y0 = o.by1 + static_cast<float>(frame.wall_px);
    std::vector<std::string> labels;
    auto apart = [&](const AxisTicks& t) {
        std::vector<float> centres, widths;
        for (double v : t.values) {
            centres.push_back(std::round(static_cast<float>(view.pixel_x(v))) + 0.5f);
            widths.push_back(o.width(tick_label(v)));
        }
        return !labels_collide(place_labels(centres, widths, -1e9f, 1e9f), 8 * u);
    };
    AxisTicks t;
    for (int most = std::max(3, static_cast<int>((o.bx1 - o.bx0) / (40 * u)));; --most) {
        t = nice_ticks(x0, x1, 3, most, false, false);
        if (apart(t)) break;
        if (most <= 3) {
            t = nice_ticks(x0, x1, 2, 2, false, false);
            break;
        }
    }
    for (double v : t.values) {
        const float px = std::round(static_cast<float>(view.pixel_x(v))) + 0.5f;
        labels.push_back(tick_label(v));
        o.list.AddLine(ImVec2(px, y0), ImVec2(px, y0 + 4 * u), kInk, u);
        const PixelRect r =
            draw_text(o.list, o.font, o.fs, ImVec2(px, y0 + 4 * u), labels.back(), 0.5f, 0.0f);
        if (boxes != nullptr) boxes->push_back(r);
    }
    return labels;
}

// The box's size under it and its colour bar; the unit goes first when that is too narrow.
void draw_box_caption(const Overlay& o, const Snapshot& s, bool colour_bar, const std::string& caption) {
    const float y = o.by1 + kCaptionDropPx * o.u();  // under the wall band and the width axis
    if (!caption.empty()) {  // wrapped to the box's width, so two boxes' captions stay apart
        o.list.AddText(o.font, o.fs, ImVec2(o.bx0, y), kInk, caption.c_str(), nullptr, o.bx1 - o.bx0);
        return;
    }
    char buf[96];
    std::snprintf(buf, sizeof buf, "x: 0..%.4g  y: 0..%.4g", s.lx, s.ly);
    std::string label = std::string(buf) + "  (units of sigma)";
    const float room = o.bx1 + 12 * o.u() + (colour_bar ? o.frame.colour_bar_w : 0.0f) - o.bx0;
    if (o.width(label) > room) label = buf;
    o.list.AddText(o.font, o.fs, ImVec2(o.bx0, y), kInk, label.c_str());
}

// "12 (2.4%)" disks beyond an end of the colour bar, or "2.4%" when that is wider than `room`.
std::string beyond_label(const Overlay& o, std::size_t n, std::size_t of, float room) {
    const double pct = 100.0 * static_cast<double>(n) / static_cast<double>(std::max<std::size_t>(of, 1));
    char p[32], both[64];
    std::snprintf(p, sizeof p, pct >= 9.95 ? "%.0f%%" : "%.1f%%", pct);
    std::snprintf(both, sizeof both, "%zu (%s)", n, p);
    return o.width(both) <= room ? both : p;
}

// The colour bar at pixel column x0 beside the box: an optional note (wrapped to the column), then
// species swatches, or the colourmap with ticks and, at an end beyond which disks lie, a triangle
// in the end colour with their number.
void draw_colour_bar(const Overlay& o, const ColourScale& scale, float x0) {
    const float u = o.u(), column = o.frame.colour_bar_w;
    const float cx0 = x0, cx1 = x0 + 14 * u;
    float cy0 = o.by0;
    const float cy1 = o.by1;
    ImDrawList& list = o.list;
    list.AddText(o.font, o.fs, ImVec2(cx0, cy0 - o.fs - 2 * u), kInk, scale.label.c_str());
    if (!scale.note.empty()) {
        for (const std::string& line :
             wrap_words(scale.note, column - 2 * u, [&](const std::string& t) { return o.width(t); })) {
            list.AddText(o.font, o.fs, ImVec2(cx0, cy0), kInk, line.c_str());
            cy0 += o.fs + u;
        }
        cy0 += 6 * u;
    }
    if (scale.categorical()) {
        const Colourmap& pal = colourmap(ColourmapId::Tab10);
        float y = cy0;
        for (std::size_t k = 0; k < scale.categories.size(); ++k) {
            const Rgba8 c = pal.category(k);
            list.AddRectFilled(ImVec2(cx0, y), ImVec2(cx1, y + 14 * u), IM_COL32(c.r, c.g, c.b, 255));
            list.AddRect(ImVec2(cx0, y), ImVec2(cx1, y + 14 * u), kInk, 0.0f, 0, u);
            list.AddText(o.font, o.fs, ImVec2(cx1 + 4 * u, y + 0.5f * (14 * u - o.fs)), kInk,
                         scale.categories[k].c_str());
            y += 18 * u;
        }
        return;
    }
    // Room for the triangles: a text line and a little more, so their numbers clear the end ticks.
    const float tri = o.fs + 6 * u;
    const float g0 = cy0 + (scale.above > 0 ? tri : 0.0f), g1 = cy1 - (scale.below > 0 ? tri : 0.0f);
    if (!(g1 - g0 > 4 * u)) return;
    auto col = [](Rgba8 c) { return IM_COL32(c.r, c.g, c.b, 255); };
    const int steps = std::max(1, static_cast<int>(g1 - g0));
    for (int k = 0; k < steps; ++k) {
        const double t = 1.0 - (k + 0.5) / steps;
        const Rgba8 c = scale.colour_at(scale.lo + t * (scale.hi - scale.lo));
        const float y = g0 + static_cast<float>(k) * (g1 - g0) / static_cast<float>(steps);
        list.AddRectFilled(ImVec2(cx0, y), ImVec2(cx1, y + (g1 - g0) / static_cast<float>(steps) + 0.5f),
                           col(c));
    }
    list.AddRect(ImVec2(cx0, g0), ImVec2(cx1 + 1, g1 + 1), kInk, 0.0f, 0, u);
    const float text_room = column - (cx1 - cx0) - 6 * u;
    const float mid = 0.5f * (cx0 + cx1 + 1);
    if (scale.above > 0) {
        const ImVec2 a(cx0, g0), b(cx1 + 1, g0), tip(mid, cy0);
        list.AddTriangleFilled(a, b, tip, col(scale.colour_at(scale.hi)));
        list.AddTriangle(a, b, tip, kInk, u);
        const std::string l = beyond_label(o, scale.above, scale.counted, text_room);
        list.AddText(o.font, o.fs, ImVec2(cx1 + 6 * u, cy0 - u), kInk, l.c_str());
    }
    if (scale.below > 0) {
        const ImVec2 a(cx0, g1 + 1), b(cx1 + 1, g1 + 1), tip(mid, cy1 + 1);
        list.AddTriangleFilled(a, tip, b, col(scale.colour_at(scale.lo)));
        list.AddTriangle(a, tip, b, kInk, u);
        const std::string l = beyond_label(o, scale.below, scale.counted, text_room);
        list.AddText(o.font, o.fs, ImVec2(cx1 + 6 * u, cy1 + u - o.fs), kInk, l.c_str());
    }
    const int target = std::clamp(static_cast<int>((g1 - g0) / (30 * u)), 2, 5);
    for (double t : axis_ticks(scale.lo, scale.hi, AxisScale::Linear, target)) {
        const float py =
            std::round(g1 - static_cast<float>((t - scale.lo) / (scale.hi - scale.lo)) * (g1 - g0)) + 0.5f;
        list.AddLine(ImVec2(cx1, py), ImVec2(cx1 + 4 * u, py), kInk, u);
        const std::string l = tick_label(t);
        list.AddText(o.font, o.fs, ImVec2(cx1 + 6 * u, std::round(py - 0.5f * o.fs)), kInk, l.c_str());
    }
}

// Where the profiles' shared span goes (they have no titles of their own), first that fits: on
// their title row; under the group (at the frame's bottom, or above the titles of a row of
// distributions under them); the same two with the run's path shortened from the left
// (".../default"); and, when the layout keeps `rows` header rows free above the title row, on
// those, wider (from the colour bar's column). No lines: no shared span, or no room.
struct ProfileCaption {
    std::vector<std::string> lines;
    float x0 = 0, y0 = 0, line_h = 0;  // the first line's top-left corner (or top-right), the line pitch
    float align_x = 0.0f;              // 1: x0 is the lines' right end
};

ProfileCaption profile_caption(const FrameLayout& f, const PlotPanels& plots, const TextWidth& width,
                               int frame_width, int frame_height, int rows) {
    ProfileCaption c;
    const std::size_t n = std::min(f.profiles.size(), plots.profiles.size());
    if (n == 0) return c;
    const std::string& span = plots.profiles.front().span;
    const bool shared = std::all_of(plots.profiles.begin(), plots.profiles.begin() + static_cast<long>(n),
                                    [&](const PlotData& p) { return p.span == span && p.title.empty(); });
    if (!shared || span.empty()) return c;
    const float u = f.ui_scale, fs = f.font_px;
    const PixelRect& first = f.profiles.front();
    const float group = f.profiles[n - 1].x1 - first.x0, row = group + 0.5f * f.profile_gap;
    const bool row_below = !f.others.empty() && f.others.front().y0 > first.y1;
    const float top = first.y1 + 6 * u + (f.profile_tick_labels ? 4 : 3) * fs + 8 * u;
    const float bottom =
        row_below ? f.others.front().y0 - fs - 8 * u : static_cast<float>(frame_height) - 3 * u;
    c.x0 = std::round(first.x0);
    c.line_h = fs + u;
    auto place = [&](const std::string& text) {
        if (width(text) <= row) {
            c.lines = {text};
            c.y0 = first.y0 - 3 * u - fs;
            return true;
        }
        const std::vector<std::string> lines = wrap_words(text, group, width);
        const float y0 = bottom - c.line_h * static_cast<float>(lines.size());
        if (y0 < top) return false;
        c.lines = lines;
        c.y0 = y0;
        return true;
    };
    if (place(span)) return c;
    const std::string short_span =
        shortened_paths(span, [&](const std::string& t) { return width(t) <= row; });
    if (place(short_span)) return c;
    // Rows kept free above the title row: from the colour bar's column to the frame's margin.
    if (rows > 0 && !f.profile_tick_labels) {
        const float x0 = f.colour_bar_w > 0 ? f.colour_bar_x : first.x0;
        const float room = static_cast<float>(frame_width) - f.margin - x0;
        for (const std::string& text : {span, short_span}) {
            const std::vector<std::string> lines = wrap_words(text, room, width);
            if (lines.size() <= static_cast<std::size_t>(rows)) {
                c.lines = lines;
                c.x0 = std::round(x0);
                c.line_h = f.header_line_px;
                c.y0 = first.y0 - 3 * u - fs - c.line_h * static_cast<float>(lines.size());
                return c;
            }
        }
    }
    return c;
}

// Where the distributions' shared span goes, first that fits: under the last panel (in full,
// then with the run's path shortened); in a row of panels, right-aligned on the last one's title
// row as far left as the titles leave free; on `rows` rows the layout keeps free above the row.
ProfileCaption others_caption(const FrameLayout& f, const PlotPanels& plots, const TextWidth& width,
                              int frame_height, int rows) {
    ProfileCaption c;
    const std::size_t n = std::min(f.others.size(), plots.others.size());
    if (n == 0) return c;
    const std::string& span = plots.others.front().span;
    const bool shared =
        !span.empty() && std::all_of(plots.others.begin(), plots.others.begin() + static_cast<long>(n),
                                     [&](const PlotData& p) { return p.span == span; });
    if (!shared) return c;
    const float u = f.ui_scale, fs = f.font_px;
    const PixelRect& last = f.others[n - 1];
    const float x0 = f.arrangement == PanelArrangement::Side ? last.x0 : f.others.front().x0,
                w = last.x1 - x0;
    const float top = last.y1 + 6 * u + 4 * fs + 8 * u, bottom = static_cast<float>(frame_height) - 3 * u;
    c.line_h = fs + u;
    c.x0 = std::round(x0);
    const std::string short_span = shortened_paths(span, [&](const std::string& t) { return width(t) <= w; });
    for (const std::string& text : {span, short_span}) {
        const std::vector<std::string> lines = wrap_words(text, w, width);
        const float y0 = bottom - c.line_h * static_cast<float>(lines.size());
        if (y0 >= top) {
            c.lines = lines;
            c.y0 = y0;
            return c;
        }
    }
    if (f.arrangement == PanelArrangement::Side) return c;
    float left = f.others.front().x0;  // the caption starts right of every title
    for (std::size_t k = 0; k < n; ++k) {
        const PlotData& p = plots.others[k];
        const std::string title = p.title.empty()     ? p.y.label
                                  : p.y.label.empty() ? p.title
                                                      : p.title + ": " + p.y.label;
        if (!title.empty()) left = std::max(left, f.others[k].x0 + width(title) + 2 * fs);
    }
    const float room = last.x1 + u - left;
    const std::string row_span =
        shortened_paths(span, [&](const std::string& t) { return width(t) <= room; });
    for (const std::string& text : {span, row_span}) {
        if (width(text) > room) continue;
        c.lines = {text};
        c.x0 = last.x1 + u;
        c.y0 = last.y0 - 3 * u - fs;
        c.align_x = 1.0f;
        return c;
    }
    if (rows > 0) {
        for (const std::string& text : {span, short_span}) {
            const std::vector<std::string> lines = wrap_words(text, w, width);
            if (lines.size() > static_cast<std::size_t>(rows)) continue;
            c.lines = lines;
            c.x0 = std::round(x0);
            c.y0 = f.others.front().y0 - 3 * u - fs - c.line_h * static_cast<float>(lines.size());
            return c;
        }
    }
    return c;
}

// One panel; when a caption under its group already says what it averages (`captioned`), its own
// span line is left out and the panel is marked as having it shown.
PlotDrawn draw_spanned_plot(const Overlay& o, const PlotData& data, const PlotLayout& pl, bool captioned) {
    if (!captioned) return draw_plot(o.list, o.font, o.fs, data, pl);
    PlotData p = data;
    p.span.clear();  // said by the caption
    PlotDrawn d = draw_plot(o.list, o.font, o.fs, p, pl);
    d.span_shown = true;
    return d;
}

// The profiles where the frame's layout puts them: beside the box sharing its heights, tick marks
// and tick labels, or in a row below it with the same heights and tick labels of their own.
void draw_profiles(const Overlay& o, const PlotPanels& plots, const BoxLayout& box,
                   const std::vector<double>& box_ticks, int frame_width, int frame_height, int caption_rows,
                   std::vector<PlotDrawn>& drawn) {
    const FrameLayout& f = o.frame;
    const float u = o.u(), gap = f.profile_gap;
    const std::size_t n = std::min(f.profiles.size(), plots.profiles.size());
    // The profiles share what they average over (one accumulator): one caption over the group
    // (profile_caption), drawn where it was planned.
    const bool row_below = n > 0 && !f.others.empty() && f.others.front().y0 > f.profiles.front().y1;
    const ProfileCaption plan = profile_caption(
        f, plots, [&](const std::string& t) { return o.width(t); }, frame_width, frame_height, caption_rows);
    for (std::size_t k = 0; k < plan.lines.size(); ++k) {
        const PixelRect r =
            draw_text(o.list, o.font, o.fs, ImVec2(plan.x0, plan.y0 + plan.line_h * static_cast<float>(k)),
                      plan.lines[k], 0.0f, 0.0f);
        if (o.captions != nullptr) o.captions->push_back(r);
    }
    const bool caption = !plan.lines.empty();
    for (std::size_t k = 0; k < n; ++k) {
        PlotLayout pl;
        pl.data = f.profiles[k];
        pl.ui_scale = u;
        const float x0 = pl.data.x0, x1 = pl.data.x1;
        // The box's heights: grid lines continue the box's tick marks.
        pl.y_range = std::make_pair(box.y_min, box.y_max);
        if (f.profile_tick_labels) {
            pl.y_ticks = height_ticks(box, pl.data.y1 - pl.data.y0, f.tick_spacing_px);
            pl.x_label_room = std::make_pair(x0 - 4 * u, x1 + 4 * u);
            pl.bottom = pl.data.y1 + 2 * o.fs + 12 * u + 2 * (o.fs + u) + 4 * u;  // and a legend below
        } else {
            pl.y_tick_labels = false;
            pl.y_ticks = box_ticks;
            // Labels may use half the gap on each side, less a pixel between neighbours.
            pl.x_label_room = std::make_pair(x0 - 0.5f * gap + 1, x1 + 0.5f * gap - 1);
            // Above the titles of a row of distributions under the profiles, else the frame's bottom.
            pl.bottom = row_below ? f.others.front().y0 - o.fs - 8 * u : static_cast<float>(frame_height) - 2;
        }
        // A wide x label wraps below if there is room.
        pl.x_label_lines = std::max(1, static_cast<int>((pl.bottom - pl.data.y1 - 8 * u) / o.fs) - 1);
        drawn.push_back(draw_spanned_plot(o, plots.profiles[k], pl, caption));
    }
}

// The other plots (distributions) where the frame's layout puts them: a column or a row. Their
// shared span (one accumulator) is said once, under the last panel.
void draw_other_plots(const Overlay& o, const PlotPanels& plots, int frame_height, int caption_rows,
                      std::vector<PlotDrawn>& drawn) {
    const FrameLayout& f = o.frame;
    const std::size_t n = std::min(f.others.size(), plots.others.size());
    const ProfileCaption plan = others_caption(
        f, plots, [&](const std::string& t) { return o.width(t); }, frame_height, caption_rows);
    for (std::size_t k = 0; k < plan.lines.size(); ++k) {
        const PixelRect r =
            draw_text(o.list, o.font, o.fs, ImVec2(plan.x0, plan.y0 + plan.line_h * static_cast<float>(k)),
                      plan.lines[k], plan.align_x, 0.0f);
        if (o.captions != nullptr) o.captions->push_back(r);
    }
    const bool caption = !plan.lines.empty();
    for (std::size_t k = 0; k < n; ++k) {
        PlotLayout pl;
        pl.data = f.others[k];
        pl.ui_scale = o.u();
        if (!(pl.data.y1 - pl.data.y0 > 20 * o.u())) {
            drawn.emplace_back();
        } else {
            drawn.push_back(draw_spanned_plot(o, plots.others[k], pl, caption));
        }
    }
}

}  // namespace

std::vector<std::string> Renderer::lay_out(const Snapshot& s, const FrameInfo& info,
                                           const PlotPanels& plots) {
    std::vector<std::string> header;
    if (options_.header) {
        ImGuiLayer& ui = impl_->overlay;
        header = header_lines(header_fields(s, info), ui.font(), ui.font_size(),
                              static_cast<float>(options_.width - options_.panel_width) -
                                  2 * 8.0f * ui_scale_for(options_.width, options_.height),
                              kMaxHeaderLines);
        // Never fewer lines than an earlier frame had: the box does not jump back and forth.
        header_lines_ = std::max(header_lines_, static_cast<int>(header.size()));
    }
    auto spec = [&] {
        FrameSpec f = frame_spec(options_, s, plots, header_lines_ + caption_rows_);
        f.others_caption_rows = other_caption_rows_;
        return f;
    };
    frame_ = lay_out_frame(spec());
    // The profiles' shared span too long for their title row and the room under them ("final
    // profiles of run DIR, t = ..."): rows above their title row are kept free for it, as header
    // lines more (from then on, so the box does not jump).
    if (!frame_.box.box_only && !frame_.profiles.empty() && !frame_.profile_tick_labels) {
        ImGuiLayer& ui = impl_->overlay;
        auto width = [&](const std::string& t) {
            return ui.font()->CalcTextSizeA(ui.font_size(), 1e9f, 0.0f, t.c_str()).x;
        };
        const int w = options_.width - options_.panel_width;
        if (profile_caption(frame_, plots, width, w, options_.height, caption_rows_).lines.empty()) {
            for (int rows = caption_rows_ + 1; rows <= 2; ++rows) {
                if (!profile_caption(frame_, plots, width, w, options_.height, rows).lines.empty()) {
                    caption_rows_ = rows;
                    frame_ = lay_out_frame(spec());
                    break;
                }
            }
        }
    }
    // The same for the distributions' span in a row under the box: a row kept above their titles.
    if (!frame_.box.box_only && !frame_.others.empty() && frame_.arrangement != PanelArrangement::Side) {
        ImGuiLayer& ui = impl_->overlay;
        auto width = [&](const std::string& t) {
            return ui.font()->CalcTextSizeA(ui.font_size(), 1e9f, 0.0f, t.c_str()).x;
        };
        if (other_caption_rows_ == 0 &&
            others_caption(frame_, plots, width, options_.height, 0).lines.empty() &&
            !others_caption(frame_, plots, width, options_.height, 1).lines.empty()) {
            other_caption_rows_ = 1;
            frame_ = lay_out_frame(spec());
        }
    }
    box_ = frame_.box;
    return header;
}

void Renderer::draw_box(const Snapshot& s, const Snapshot* second) {
    scale_ = colour_particles(s, options_.colour, options_.range, impl_->colours, options_.colourmap,
                              &impl_->outline_only, options_.colour_species);
    glDisable(GL_SCISSOR_TEST);
    glClearColor(1.0f, 1.0f, 1.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    // Zoomed: the view's mapping, cut to the box's frame (its wall bands included).
    auto options_for = [&](const BoxLayout& frame, const BoxLayout& view) {
        BoxDrawOptions d{options_.arrows, options_.trail, {0, 0, 0, 0}, frame_.ui_scale};
        if (view.scale != frame.scale) {
            d.clip[0] = static_cast<int>(std::lround(frame.gl_origin_x()));
            d.clip[1] = static_cast<int>(std::lround(frame.gl_y(frame.y_min) - frame.wall_px));
            d.clip[2] = static_cast<int>(std::lround(frame.width_px()));
            d.clip[3] = static_cast<int>(std::lround(frame.height_px() + 2 * frame.wall_px));
        }
        return d;
    };
    impl_->disks.draw(s, impl_->colours, view_, options_.width, options_.height, options_for(box_, view_),
                      impl_->outline_only);
    if (second == nullptr) return;
    // The first box's scale for both, unless the caller fixed one.
    ColourRange range = options_.range;
    if (!scale_.categorical()) {
        range.lo = range.lo.value_or(scale_.lo);
        range.hi = range.hi.value_or(scale_.hi);
    }
    colour_particles(*second, options_.colour, range, impl_->colours, options_.colourmap,
                     &impl_->outline_only, options_.colour_species);
    if (!impl_->second_disks) impl_->second_disks = std::make_unique<DiskRenderer>();
    impl_->second_disks->draw(*second, impl_->colours, view2_, options_.width, options_.height,
                              options_for(box2_, view2_), impl_->outline_only);
}

void Renderer::draw_overlay(const Snapshot& s, const Snapshot* second, const FrameInfo& info,
                            const std::vector<std::string>& header, const PlotPanels& plots,
                            const UiPass& pass) {
    ImGuiLayer& ui = impl_->overlay;
    if (pass.input) pass.input(ui.io());
    ImDrawList& list = ui.begin(options_.width, options_.height);
    profiles_drawn_.clear();
    box_x_ticks_.clear();
    box_y_ticks_.clear();
    box_x_tick_boxes_.clear();
    box_y_tick_boxes_.clear();
    captions_drawn_.clear();
    others_drawn_.clear();
    if (!box_.box_only) {  // else no room for text: the box alone
        const Overlay o{list,
                        ui.font(),
                        ui.font_size(),
                        static_cast<float>(box_.left),
                        static_cast<float>(box_.top),
                        static_cast<float>(box_.left + box_.width_px()),
                        static_cast<float>(box_.top + box_.height_px()),
                        frame_,
                        &captions_drawn_};
        draw_header(o, header);
        const std::vector<double> height_ticks = draw_height_axis(o, view_, box_y_tick_boxes_);
        box_y_ticks_.clear();
        for (double t : height_ticks) box_y_ticks_.push_back(tick_label(t));
        box_x_ticks_ = draw_width_axis(o, box_, view_, &box_x_tick_boxes_);
        auto caption = [&](std::size_t k) -> std::string {
            if (k < info.box_captions.size() && !info.box_captions[k].empty()) return info.box_captions[k];
            if (view_.scale == box_.scale) return "";
            // Zoomed: the part of the box in view.
            const double vx0 = (box_.left - view_.left) / view_.scale;
            char buf[128];
            std::snprintf(buf, sizeof buf, "view x: %.4g..%.4g  y: %.4g..%.4g  (zoom %.3gx)", vx0,
                          vx0 + box_.lx / options_.view.zoom, view_.y_min, view_.y_max, options_.view.zoom);
            return buf;
        };
        draw_box_caption(o, s, options_.colour_bar && second == nullptr, caption(0));
        float right = o.bx1;
        if (second != nullptr) {
            Overlay o2 = o;
            o2.bx0 = static_cast<float>(box2_.left);
            o2.bx1 = right = static_cast<float>(box2_.left + box2_.width_px());
            draw_box_caption(o2, *second, options_.colour_bar, caption(1));
            draw_width_axis(o2, box2_, view2_);
        }
        // The colour bar follows the box(es): one column right of the last.
        if (options_.colour_bar) draw_colour_bar(o, scale_, frame_.colour_bar_x);
        if (!plots.empty()) {
            draw_profiles(o, plots, view_, height_ticks, options_.width - options_.panel_width,
                          options_.height, caption_rows_, profiles_drawn_);
            // Beside the box the profiles share its height axis (and its tick labels).
            if (!frame_.profile_tick_labels)
                for (PlotDrawn& d : profiles_drawn_) d.y_ticks = box_y_ticks_;
            draw_other_plots(o, plots, options_.height, other_caption_rows_, others_drawn_);
        }
    }
    if (pass.widgets) pass.widgets();
    ui.end();
}

void Renderer::present(int width, int height) const {
    impl_->target.blit_to_default(width, height);
}

void Renderer::read_presented(int width, int height, Image& out) {
    read_default_framebuffer(width, height, out);
}

void Renderer::set_options(const RendererOptions& options) {
    if (options.width != options_.width || options.height != options_.height)
        throw std::invalid_argument("Renderer::set_options: the frame size is fixed at construction");
    options_ = options;
}

void Renderer::render(const Snapshot& s, const FrameInfo& info, const PlotPanels& plots, Image& out) {
    render(s, info, plots, out, UiPass{});
}

void Renderer::render(const Snapshot& s, const FrameInfo& info, const PlotPanels& plots, Image& out,
                      const UiPass& pass) {
    render_frame(s, nullptr, info, plots, out, pass);
}

void Renderer::render_pair(const Snapshot& a, const Snapshot& b, const FrameInfo& info,
                           const PlotPanels& plots, Image& out, const UiPass& pass) {
    if (options_.boxes != 2) throw std::invalid_argument("Renderer::render_pair needs options.boxes = 2");
    render_frame(a, &b, info, plots, out, pass);
}

void Renderer::render_frame(const Snapshot& s, const Snapshot* second, const FrameInfo& info,
                            const PlotPanels& plots, Image& out, const UiPass& pass) {
    const std::vector<std::string> header = lay_out(s, info, plots);
    // The second box: one gap right of the first, in the first one's room (at the same scale when it
    // is as large, e.g. when the worlds differ in alpha; smaller to fit when it is larger).
    box2_ = box_;
    if (second != nullptr) {
        box2_.left = box_.left + box_.width_px() + kPairGapPx;
        box2_.lx = second->lx;
        box2_.y_min = second->y_min();
        box2_.y_max = second->y_max();
        const double fit = std::min({1.0, box_.lx / std::max(box2_.lx, 1e-9),
                                     (box_.y_max - box_.y_min) / std::max(box2_.y_max - box2_.y_min, 1e-9)});
        box2_.scale = box_.scale * fit;
        box2_.top = box_.top + box_.height_px() - box2_.height_px();  // both stand on the same floor
    }
    view_ = zoomed_layout(box_, options_.view);
    view2_ = zoomed_layout(box2_, options_.view);
    // The box from the cache when asked and still the same picture (only the header and overlay
    // change: the options that shape the box, and its layout, are those it was drawn with).
    const RendererOptions& c = cached_options_;
    const bool same = box_cached_ && c.colour == options_.colour && c.range.lo == options_.range.lo &&
                      c.range.hi == options_.range.hi && c.colourmap == options_.colourmap &&
                      c.colour_species == options_.colour_species && c.arrows == options_.arrows &&
                      c.trail == options_.trail && c.boxes == options_.boxes &&
                      c.view.zoom == options_.view.zoom && c.view.cx == options_.view.cx &&
                      c.view.cy == options_.view.cy && c.panel_width == options_.panel_width &&
                      cached_box_.left == box_.left && cached_box_.top == box_.top &&
                      cached_box_.scale == box_.scale;
    if (pass.reuse_box && options_.cache_box && same) {
        impl_->box_cache->copy_to(impl_->target);
        impl_->target.bind();
    } else {
        impl_->target.bind();
        draw_box(s, second);
        box_cached_ = false;
        if (options_.cache_box) {
            if (!impl_->box_cache)
                impl_->box_cache = std::make_unique<Framebuffer>(options_.width, options_.height);
            impl_->target.copy_to(*impl_->box_cache);
            impl_->target.bind();
            box_cached_ = true;
            cached_options_ = options_;
            cached_box_ = box_;
        }
    }
    draw_overlay(s, second, info, header, plots, pass);
    impl_->target.read(out);
    Framebuffer::unbind();
}

}  // namespace vg::render
