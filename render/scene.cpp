#include "render/scene.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <vector>

#include "render/disk_renderer.hpp"
#include "render/gl_program.hpp"
#include "render/imgui_layer.hpp"
#include "render/plot_draw.hpp"

namespace vg::render {
namespace {

constexpr float kHeaderPx = 20.0f;      // a one-line header
constexpr float kHeaderLinePx = 15.0f;  // each further header line
constexpr int kMaxHeaderLines = 4;      // fields beyond are dropped (a very narrow frame)
constexpr float kMargin = 8.0f;
constexpr float kAxisPx = 44.0f;       // room left of the box for its height tick labels
constexpr float kBottomPx = 36.0f;     // room below for tick labels and axis labels
constexpr float kColourBarPx = 86.0f;  // bar, ticks, labels
constexpr double kMinBoxRoom = 48.0;   // least room (px) for the box beside the labels, else box alone
constexpr double kBoxOnlyWallPx = 4.0, kBoxOnlyMargin = 2.0;  // wall bands and side margins, box alone
constexpr ImU32 kInk = IM_COL32(40, 40, 40, 255);

std::string wall_name(WallKind k) {
    switch (k) {
        case WallKind::Sawtooth:
            return "vibrating";
        case WallKind::Sinusoidal:
            return "sinusoidal";
        case WallKind::Thermal:
            return "thermal";
        case WallKind::Elastic:
            return "elastic";
        case WallKind::Periodic:
            return "periodic";
        default:
            return "moving";
    }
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
    std::snprintf(buf, sizeof buf, "t = %.2f", s.time);
    fields.push_back({buf, 13});  // t = 100000.00
    std::snprintf(buf, sizeof buf, "collisions = %llu",
                  static_cast<unsigned long long>(s.counters.collisions));
    fields.push_back({buf, 23});  // 10^10 collisions
    buf[0] = '\0';
    if (info.collisions_per_second >= 0)
        std::snprintf(buf, sizeof buf, "%.3g coll/s", info.collisions_per_second);
    fields.push_back({buf, 15});  // 1.23e+06 coll/s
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

// Header height for `lines` lines of text: the first line keeps the room a one-line header always
// had, each further one adds a line of the font.
double header_px(int lines) {
    return lines > 0 ? kHeaderPx + kHeaderLinePx * static_cast<double>(lines - 1) : 0.0;
}

}  // namespace

struct Renderer::Impl {
    Framebuffer target;
    DiskRenderer disks;
    ImGuiLayer overlay;
    std::vector<Rgba8> colours;
    Impl(int w, int h) : target(w, h) {}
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

BoxLayout layout_box(const SceneOptions& o, const Snapshot& s, const PlotPanels& plots, int header_lines) {
    BoxLayout b;
    b.lx = s.lx;
    // The whole reach of moving walls, not where they are now: the box does not jump between frames.
    b.y_min = s.y_min();
    b.y_max = s.y_max();
    b.frame_height = o.height;
    b.wall_px = 8.0;
    const double lx = std::max(s.lx, 1e-9), height = std::max(b.y_max - b.y_min, 1e-9);
    const double top = (o.header ? header_px(header_lines) : 0.0) + kMargin + b.wall_px;
    const double avail_h = o.height - top - b.wall_px - kBottomPx;
    const double right = o.colour_bar ? kColourBarPx : kMargin;
    const double width = o.width;
    const double share = plots.profiles.size() > 4 ? 0.36 : 0.42;
    const double avail_w = !plots.empty() ? share * width : width - kAxisPx - right;
    if (avail_h >= kMinBoxRoom && avail_w >= kMinBoxRoom) {
        b.scale = std::min(avail_h / height, avail_w / lx);
        b.left = kAxisPx;
        b.top = std::floor(top);
        return b;
    }
    // A frame too small for the labels (e.g. a 64x64 thumbnail, or 4000x64) gets the box alone,
    // fitted and centred, rather than a refusal: every size of kMinFrameSide..kMaxFrameSide is
    // accepted, and someone asking for a tiny picture wants the gas in it, not a box spilling out.
    b.box_only = true;
    b.wall_px = kBoxOnlyWallPx;
    const double room_w = std::max(1.0, width - 2.0 * kBoxOnlyMargin),
                 room_h = std::max(1.0, o.height - 2.0 * b.wall_px);
    b.scale = std::min(room_h / height, room_w / lx);
    b.left = std::floor(0.5 * (width - b.scale * lx));
    b.top = std::floor(0.5 * (o.height - b.scale * height));
    return b;
}

Renderer::Renderer(const SceneOptions& options) : options_(options) {
    if (options.width < kMinFrameSide || options.height < kMinFrameSide || options.width > kMaxFrameSide ||
        options.height > kMaxFrameSide) {
        throw std::invalid_argument("frame size " + std::to_string(options.width) + "x" +
                                    std::to_string(options.height) + " is outside " +
                                    std::to_string(kMinFrameSide) + ".." + std::to_string(kMaxFrameSide) +
                                    " pixels per side");
    }
    impl_ = std::make_unique<Impl>(options.width, options.height);
}

Renderer::~Renderer() = default;

void Renderer::render(const Snapshot& s, const FrameInfo& info, const PlotPanels& plots, Image& out) {
    const int W = options_.width, H = options_.height;
    ImGuiLayer& ui = impl_->overlay;
    std::vector<std::string> header;
    if (options_.header) {
        header = header_lines(header_fields(s, info), ui.font(), ui.font_size(),
                              static_cast<float>(W) - 2 * kMargin, kMaxHeaderLines);
        // Never fewer lines than an earlier frame had: the box does not jump back and forth.
        header_lines_ = std::max(header_lines_, static_cast<int>(header.size()));
    }
    box_ = layout_box(options_, s, plots, header_lines_);
    scale_ = color_particles(s, options_.color, options_.range, impl_->colours);

    impl_->target.bind();
    glDisable(GL_SCISSOR_TEST);
    glClearColor(1.0f, 1.0f, 1.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    impl_->disks.draw(s, impl_->colours, box_, W, H, BoxDrawOptions{options_.arrows, options_.trail});

    ImDrawList& list = ui.begin(W, H);
    if (box_.box_only) {  // no room for text: the box alone
        ui.end();
        impl_->target.read(out);
        return;
    }
    ImFont* font = ui.font();
    const float fs = ui.font_size();
    const float bx0 = static_cast<float>(box_.left), by0 = static_cast<float>(box_.top);
    const float bx1 = static_cast<float>(box_.left + box_.width_px());
    const float by1 = static_cast<float>(box_.top + box_.height_px());

    for (std::size_t k = 0; k < header.size(); ++k) {
        list.AddText(font, fs, ImVec2(kMargin, 4.0f + kHeaderLinePx * static_cast<float>(k)), kInk,
                     header[k].c_str());
    }

    // Height axis of the box (shared by the profile plots): ticks on the left in units of sigma,
    // over every height drawn (below 0 and above ly where sinusoidal walls reach).
    const std::vector<double> height_ticks = axis_ticks(box_.y_min, box_.y_max, AxisScale::Linear,
                                                        std::max(2, static_cast<int>((by1 - by0) / 50)));
    for (double t : height_ticks) {
        const float py = std::round(static_cast<float>(box_.pixel_row(t))) + 0.5f;
        list.AddLine(ImVec2(bx0 - 12, py), ImVec2(bx0 - 8, py), kInk);
        draw_text(list, font, fs, ImVec2(bx0 - 14, py), tick_label(t), 1.0f, 0.5f);
    }
    {
        // Under the box and its colour bar; the unit goes first when that is too narrow.
        char buf[96];
        std::snprintf(buf, sizeof buf, "x: 0..%.4g  y: 0..%.4g", s.lx, s.ly);
        std::string label = std::string(buf) + "  (units of sigma)";
        const float room = bx1 + 12 + (options_.colour_bar ? kColourBarPx : 0.0f) - bx0;
        if (font->CalcTextSizeA(fs, 1e9f, 0.0f, label.c_str()).x > room) label = buf;
        list.AddText(font, fs, ImVec2(bx0, by1 + 12), kInk, label.c_str());
    }

    // Colour bar right of the box.
    float cursor = bx1 + 12;
    if (options_.colour_bar) {
        const float cx0 = cursor, cx1 = cursor + 14, cy0 = by0, cy1 = by1;
        if (scale_.categorical()) {
            const Colormap& pal = colormap(ColormapId::Tab10);
            float y = cy0;
            for (std::size_t k = 0; k < scale_.categories.size(); ++k) {
                const Rgba8 c = pal.category(k);
                list.AddRectFilled(ImVec2(cx0, y), ImVec2(cx1, y + 14), IM_COL32(c.r, c.g, c.b, 255));
                list.AddRect(ImVec2(cx0, y), ImVec2(cx1, y + 14), kInk);
                list.AddText(font, fs, ImVec2(cx1 + 4, y), kInk, scale_.categories[k].c_str());
                y += 18;
            }
        } else {
            const Colormap& map = colormap(scale_.map);
            const int steps = std::max(1, static_cast<int>(cy1 - cy0));
            for (int k = 0; k < steps; ++k) {
                const Rgba8 c = map.at(1.0 - (k + 0.5) / steps);
                const float y = cy0 + static_cast<float>(k);
                list.AddRectFilled(ImVec2(cx0, y), ImVec2(cx1, y + 1), IM_COL32(c.r, c.g, c.b, 255));
            }
            list.AddRect(ImVec2(cx0, cy0), ImVec2(cx1 + 1, cy1 + 1), kInk);
            for (double t : axis_ticks(scale_.lo, scale_.hi, AxisScale::Linear, 5)) {
                const float py =
                    std::round(cy1 -
                               static_cast<float>((t - scale_.lo) / (scale_.hi - scale_.lo)) * (cy1 - cy0)) +
                    0.5f;
                list.AddLine(ImVec2(cx1, py), ImVec2(cx1 + 4, py), kInk);
                const std::string l = tick_label(t);
                list.AddText(font, fs, ImVec2(cx1 + 6, std::round(py - 0.5f * fs)), kInk, l.c_str());
            }
        }
        list.AddText(font, fs, ImVec2(cx0, cy0 - fs - 2), kInk, scale_.label.c_str());
        cursor += kColourBarPx;
    }

    // Plots: profiles share the box's height axis; the others fill a column on the right.
    if (!plots.empty()) {
        // Narrow frames: drop the distribution column first, then the profiles, rather than draw
        // panels too thin to read.
        const float right_edge = static_cast<float>(W) - kMargin;
        const float gap = 14.0f;
        const float others_column = std::max(160.0f, 0.24f * static_cast<float>(W));
        auto profile_width = [&](bool with_others) {
            const float others = with_others ? others_column + 12.0f : 0.0f;
            const auto n = static_cast<float>(std::max<std::size_t>(plots.profiles.size(), 1));
            return (right_edge - others - cursor - gap * (n - 1)) / n;
        };
        bool show_others = !plots.others.empty();
        if (show_others && !plots.profiles.empty() && profile_width(true) < 50.0f) show_others = false;
        const bool show_profiles = !plots.profiles.empty() && profile_width(show_others) >= 30.0f;
        if (!show_profiles && show_others && right_edge - cursor < 160.0f + kAxisPx) {
            show_others = false;
        }
        if (show_profiles) {
            const float w = profile_width(show_others);
            for (std::size_t k = 0; k < plots.profiles.size(); ++k) {
                PlotLayout pl;
                const float x0 = std::round(cursor + static_cast<float>(k) * (w + gap));
                pl.data = {x0, by0, std::round(x0 + w), by1};
                pl.y_tick_labels = false;
                // The box's heights and its ticks: grid lines continue the box's tick marks.
                pl.y_range = std::make_pair(box_.y_min, box_.y_max);
                pl.y_ticks = height_ticks;
                // Labels may use half the gap on each side, less a pixel between neighbours; a wide x
                // label wraps below if there is room.
                pl.x_label_room = std::make_pair(x0 - 0.5f * gap + 1, std::round(x0 + w) + 0.5f * gap - 1);
                pl.x_label_lines = std::max(1, static_cast<int>((static_cast<float>(H) - by1 - 8) / fs) - 1);
                draw_plot(list, font, fs, plots.profiles[k], pl);
            }
        }
        if (show_others) {
            const float x0 = show_profiles ? right_edge - others_column + kAxisPx : cursor + kAxisPx;
            const float x1 = right_edge;
            const float top = by0, bottom = static_cast<float>(H) - kBottomPx;
            const auto n = static_cast<float>(plots.others.size());
            const float h = (bottom - top) / n;
            for (std::size_t k = 0; k < plots.others.size(); ++k) {
                PlotLayout pl;
                // Room below each plot for its tick labels and x label, above the next for its title.
                const float y0 = std::round(top + static_cast<float>(k) * h + (k > 0 ? fs + 8 : 0.0f));
                pl.data = {std::round(x0), y0, x1,
                           std::round(top + static_cast<float>(k + 1) * h - (2 * fs + 12))};
                if (pl.data.y1 - pl.data.y0 > 20) draw_plot(list, font, fs, plots.others[k], pl);
            }
        }
    }
    ui.end();
    impl_->target.read(out);
}

}  // namespace vg::render
