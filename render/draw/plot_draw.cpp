// The plot widget on a Dear ImGui draw list: frame, grid, ticks, labels, series and legend.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <optional>
#include <tuple>

#include "render/draw/axis_scale.hpp"
#include "render/draw/colourmap.hpp"
#include "render/draw/plot_draw.hpp"
#include "render/draw/text_fit.hpp"

namespace vg::render {
namespace {

constexpr ImU32 kInk = IM_COL32(40, 40, 40, 255);
constexpr ImU32 kGrid = IM_COL32(225, 225, 225, 255);

ImU32 to_imu32(std::uint32_t rgb, std::uint8_t alpha = 255) {
    return IM_COL32((rgb >> 16) & 0xff, (rgb >> 8) & 0xff, rgb & 0xff, alpha);
}

bool usable(double v, AxisScale scale) {
    return std::isfinite(v) && (scale == AxisScale::Linear || v > 0);
}

// Autoscaled range of one coordinate over all series: the points that carry weight
// (axis_scale.hpp) and their error bars, padded; decades for log axes. Axis::min/max override.
std::pair<double, double> data_range(const PlotData& p, bool want_x, const Axis& axis) {
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (const Series& s : p.series) {
        const auto& v = want_x ? s.x : s.y;
        const auto& other = want_x ? s.y : s.x;
        std::vector<double> usable_v(v.size(), std::numeric_limits<double>::quiet_NaN());
        for (std::size_t i = 0; i < v.size(); ++i) {
            // A point the plot cannot place (a gap in the other coordinate) sets no range.
            if (usable(v[i], axis.scale) && i < other.size() && std::isfinite(other[i])) usable_v[i] = v[i];
        }
        const std::vector<bool> keep = carries_weight(usable_v, s.weight);
        for (std::size_t i = 0; i < v.size(); ++i) {
            if (!keep[i]) continue;
            const double a = v[i];
            lo = std::min(lo, a);
            hi = std::max(hi, a);
            // Error bars are inside the range (their upper ends; lower ends that a log axis allows).
            const double e = !want_x && i < s.y_err.size() && std::isfinite(s.y_err[i]) ? s.y_err[i] : 0.0;
            if (e > 0) {
                hi = std::max(hi, a + e);
                if (usable(a - e, axis.scale)) lo = std::min(lo, a - e);
            }
        }
    }
    if (!(lo <= hi)) {
        lo = axis.scale == AxisScale::Log ? 0.1 : 0.0;
        hi = 1.0;
    }
    if (axis.scale == AxisScale::Log) {
        lo = std::pow(10.0, std::floor(std::log10(lo) + 1e-9));
        // Headroom above the largest value: a point on the top decade line was cut by the frame.
        hi = std::pow(10.0, std::ceil(std::log10(1.1 * hi) - 1e-9));
        if (hi <= lo) hi = lo * 10.0;
    } else {
        // Values equal up to rounding (a profile of one or two disks) count as equal: padding by a
        // fraction of a rounding-size spread leaves no room for ticks.
        if (hi - lo <= 1e-9 * std::max(std::fabs(lo), std::fabs(hi))) {
            const double d = lo == 0 ? 1.0 : 0.1 * std::fabs(lo);
            lo -= d;
            hi += d;
        } else {
            const double pad = 0.05 * (hi - lo);
            // Keep 0 as the edge when the data starts at 0 (densities, temperatures).
            lo = lo == 0.0 ? 0.0 : lo - pad;
            hi += pad;
        }
    }
    if (axis.min) lo = *axis.min;
    if (axis.max) hi = *axis.max;
    if (!(hi > lo)) hi = lo + (axis.scale == AxisScale::Log ? 9.0 * lo : 1.0);
    return {lo, hi};
}

// The power of ten of the largest tick: labels in its units are at most a digit and a decimal.
int tick_exponent(const std::vector<double>& ticks) {
    double m = 0;
    for (double t : ticks) m = std::max(m, std::fabs(t));
    return m > 0 ? static_cast<int>(std::floor(std::log10(m) + 1e-9)) : 0;
}

// At least three ticks on a log axis: its decades, or 1-2-5 within them (axis_ticks), thinned
// to no fewer than three.
std::vector<double> log_ticks(double lo, double hi, int max_count) {
    std::vector<double> t = axis_ticks(lo, hi, AxisScale::Log, std::max(max_count, 3));
    if (t.size() < 3) t = axis_ticks(lo, hi, AxisScale::Log, 64);
    return t;
}

struct Mapping {
    double lo, hi;
    AxisScale scale;
    float p0, p1;  // pixels of lo and hi
    float operator()(double v) const {
        const double t = scale == AxisScale::Log
                             ? (std::log10(v) - std::log10(lo)) / (std::log10(hi) - std::log10(lo))
                             : (v - lo) / (hi - lo);
        return p0 + static_cast<float>(t) * (p1 - p0);
    }
};

// Ticks of one axis as chosen for its labels' room.
struct ChosenTicks {
    std::vector<double> values;
    double lo = 0.0, hi = 1.0;  // the axis range (widened to whole steps at an autoscaled end)
    int exponent = 0;           // labels in units of 10^exponent (said in the axis label); 0 = plain
};

std::string label_of(double v, int exponent) {
    return tick_label(exponent == 0 ? v : v / std::pow(10.0, exponent));
}

// Whether labels of these ticks (axis lo..hi) keep clear of each other: (values, lo, hi, exponent).
using TicksFit = std::function<bool(const std::vector<double>&, double, double, int)>;

// Linear ticks: the densest nice step from `most` labels down to three whose labels keep clear of
// each other; else three in units of a power of ten ("0.020.0250.03" -> "2 2.5 3", x1e-2); else
// two, plain or in such units. A panel too narrow for even two keeps the two, as short as they get.
ChosenTicks choose_linear(double lo, double hi, bool widen_lo, bool widen_hi, int most,
                          const TicksFit& fits) {
    for (int m = std::max(most, 3); m >= 3; --m) {
        const AxisTicks t = nice_ticks(lo, hi, 3, m, widen_lo, widen_hi);
        if (t.values.empty()) return {{}, lo, hi, 0};
        if (fits(t.values, t.lo, t.hi, 0)) return {t.values, t.lo, t.hi, 0};
    }
    // In units of the largest tick's power of ten ("0.9 0.95 1") or of the step's ("90 95 100").
    auto exponents = [](const AxisTicks& t) {
        std::vector<int> e{tick_exponent(t.values)};
        if (t.step > 0) {
            const int of_step = static_cast<int>(std::floor(std::log10(t.step) + 1e-9));
            for (int k = e.front() - 1; k >= of_step; --k) e.push_back(k);
        }
        return e;
    };
    for (int m = std::max(most, 3); m >= 3; --m) {
        const AxisTicks t = nice_ticks(lo, hi, 3, m, widen_lo, widen_hi);
        for (int e : exponents(t))
            if (e != 0 && fits(t.values, t.lo, t.hi, e)) return {t.values, t.lo, t.hi, e};
    }
    const AxisTicks two = nice_ticks(lo, hi, 2, 2, widen_lo, widen_hi);
    if (fits(two.values, two.lo, two.hi, 0)) return {two.values, two.lo, two.hi, 0};
    const std::vector<int> e2 = exponents(two);
    for (int e : e2)
        if (e != 0 && fits(two.values, two.lo, two.hi, e)) return {two.values, two.lo, two.hi, e};
    return {two.values, two.lo, two.hi, e2.back()};
}

// Log ticks: every other one dropped while their labels collide, down to two.
ChosenTicks choose_log(double lo, double hi, int most, const TicksFit& fits) {
    std::vector<double> v = log_ticks(lo, hi, most);
    while (v.size() > 2 && !fits(v, lo, hi, 0)) {
        std::vector<double> kept;
        for (std::size_t k = 0; k < v.size(); k += 2) kept.push_back(v[k]);
        if (kept.size() < 2) kept = {v.front(), v.back()};
        v = std::move(kept);
    }
    return {v, lo, hi, 0};
}

// Where a legend of this size goes: the corner of the data area (top right, top left, bottom
// right, bottom left, in that order of preference) that covers the fewest of `samples` (the
// series' points and points along their lines). Returns its rectangle and how many it covers.
std::pair<PixelRect, int> legend_corner(const PixelRect& r, float w, float h, float inset,
                                        const std::vector<ImVec2>& samples) {
    const PixelRect corners[] = {{r.x1 - inset - w, r.y0 + inset, r.x1 - inset, r.y0 + inset + h},
                                 {r.x0 + inset, r.y0 + inset, r.x0 + inset + w, r.y0 + inset + h},
                                 {r.x1 - inset - w, r.y1 - inset - h, r.x1 - inset, r.y1 - inset},
                                 {r.x0 + inset, r.y1 - inset - h, r.x0 + inset + w, r.y1 - inset}};
    std::pair<PixelRect, int> best{corners[0], -1};
    for (const PixelRect& c : corners) {
        int covered = 0;
        for (const ImVec2& p : samples)
            covered +=
                p.x >= c.x0 - inset && p.x <= c.x1 + inset && p.y >= c.y0 - inset && p.y <= c.y1 + inset;
        if (best.second < 0 || covered < best.second) best = {c, covered};
    }
    return best;
}

}  // namespace

PixelRect draw_text(ImDrawList& list, ImFont* font, float size, ImVec2 at, const std::string& s,
                    float align_x, float align_y) {
    const ImVec2 extent = font->CalcTextSizeA(size, 1e9f, 0.0f, s.c_str());
    const float x = std::round(at.x - align_x * extent.x), y = std::round(at.y - align_y * extent.y);
    list.AddText(font, size, ImVec2(x, y), kInk, s.c_str());
    return {x, y, x + extent.x, y + extent.y};
}

std::uint32_t series_colour(std::size_t k) {
    const Rgba8 c = colourmap(ColourmapId::Tab10).category(k);
    return (std::uint32_t{c.r} << 16) | (std::uint32_t{c.g} << 8) | c.b;
}

PlotDrawn draw_plot(ImDrawList& list, ImFont* font, float fs, const PlotData& plot,
                    const PlotLayout& layout) {
    const PixelRect r = layout.data;
    const float u = layout.ui_scale;  // lengths of a 1280x720 frame times this
    PlotDrawn drawn;
    auto text_width = [&](const std::string& text) {
        return font->CalcTextSizeA(fs, 1e9f, 0.0f, text.c_str()).x;
    };
    // Neighbouring tick labels keep this far apart (less would read "0 0.050.1").
    const float x_gap = 5 * u, y_gap = 2 * u;
    // x tick labels stay inside the label room (panels side by side), else are centred on their ticks.
    const float room_lo = layout.x_label_room ? layout.x_label_room->first : -1e9f,
                room_hi = layout.x_label_room ? layout.x_label_room->second : 1e9f;
    auto x_spans = [&](const std::vector<double>& v, double lo, double hi, int exponent) {
        const Mapping m{lo, hi, plot.x.scale, r.x0, r.x1};
        std::vector<float> centres, widths;
        for (double t : v) {
            centres.push_back(std::round(m(t)) + 0.5f);
            widths.push_back(text_width(label_of(t, exponent)));
        }
        return place_labels(centres, widths, room_lo, room_hi);
    };
    const TicksFit x_fits = [&](const std::vector<double>& v, double lo, double hi, int exponent) {
        return !labels_collide(x_spans(v, lo, hi, exponent), x_gap);
    };
    const auto [x_data_lo, x_data_hi] = data_range(plot, true, plot.x);
    const ChosenTicks xc =
        plot.x.scale == AxisScale::Log
            ? choose_log(x_data_lo, x_data_hi, std::max(3, static_cast<int>((r.x1 - r.x0) / (60 * u))),
                         x_fits)
            : choose_linear(x_data_lo, x_data_hi, !plot.x.min, !plot.x.max,
                            std::max(3, static_cast<int>((r.x1 - r.x0) / (40 * u))), x_fits);
    const double xlo = xc.lo, xhi = xc.hi;
    const int x_exponent = xc.exponent;

    double ylo = 0, yhi = 1;
    std::vector<double> yv;
    const AxisScale y_scale = layout.y_range ? AxisScale::Linear : plot.y.scale;
    // y labels (one text line each, centred on their ticks) must not touch vertically.
    const TicksFit y_fits = [&](const std::vector<double>& v, double lo, double hi, int) {
        const Mapping m{lo, hi, y_scale, r.y1, r.y0};
        std::vector<float> centres;
        for (auto it = v.rbegin(); it != v.rend(); ++it) centres.push_back(std::round(m(*it)) + 0.5f);
        return !labels_collide(place_labels(centres, std::vector<float>(v.size(), fs), -1e9f, 1e9f), y_gap);
    };
    if (layout.y_range) {
        std::tie(ylo, yhi) = *layout.y_range;
    } else {
        std::tie(ylo, yhi) = data_range(plot, false, plot.y);
    }
    if (layout.y_ticks) {
        yv = *layout.y_ticks;
    } else {
        const int most = std::max(3, static_cast<int>((r.y1 - r.y0) / (2 * fs)));
        const ChosenTicks yc = plot.y.scale == AxisScale::Log
                                   ? choose_log(ylo, yhi, most, y_fits)
                                   : choose_linear(ylo, yhi, !plot.y.min, !plot.y.max, most, y_fits);
        yv = yc.values;
        ylo = yc.lo;
        yhi = yc.hi;
    }
    // Where the data are drawn (points, and points every 2 px along lines): what a legend must
    // not cover.
    auto data_samples = [&](const Mapping& sx, const Mapping& sy) {
        std::vector<ImVec2> out;
        for (const Series& s : plot.series) {
            ImVec2 last(0, 0);
            bool have_last = false;  // a point before this one on the same line
            for (std::size_t i = 0; i < std::min(s.x.size(), s.y.size()); ++i) {
                if (!usable(s.x[i], sx.scale) || !usable(s.y[i], sy.scale)) {
                    have_last = false;
                    continue;
                }
                const ImVec2 p(sx(s.x[i]), sy(s.y[i]));
                if (have_last && s.line) {
                    const float len = std::hypot(p.x - last.x, p.y - last.y);
                    const int n = std::min(2000, static_cast<int>(len / (2 * u)));
                    for (int k = 1; k <= n; ++k) {
                        const float t = static_cast<float>(k) / static_cast<float>(n + 1);
                        out.push_back(ImVec2(last.x + t * (p.x - last.x), last.y + t * (p.y - last.y)));
                    }
                }
                out.push_back(p);
                last = p;
                have_last = true;
            }
        }
        return out;
    };
    // The legend's size (two or more labelled series), and whether it goes inside.
    std::size_t labelled = 0;
    float legend_text_w = 0;
    for (const Series& s : plot.series) {
        if (s.label.empty()) continue;
        ++labelled;
        legend_text_w = std::max(legend_text_w, text_width(s.label));
    }
    const float line_h = fs + 2 * u;
    const float legend_h = line_h * static_cast<float>(labelled) + 4 * u;
    const bool roomy = legend_text_w + 32 * u <= r.x1 - r.x0;
    const float swatch_w = roomy ? 14 * u : 10 * u, inset = roomy ? 4 * u : 2 * u;
    const float legend_w = legend_text_w + swatch_w + 10 * u;
    const bool legend_inside =
        labelled >= 2 && legend_w + 2 * inset <= r.x1 - r.x0 && legend_h + 2 * inset <= r.y1 - r.y0;
    // Every corner covers data (Fig. 13's T_1 rises into both top corners): an autoscaled linear
    // top is raised until the top-right corner is free, if the legend takes less than half the height.
    if (legend_inside && !layout.y_range && !layout.y_ticks && !plot.y.max &&
        plot.y.scale == AxisScale::Linear && legend_h + 2 * inset < 0.5f * (r.y1 - r.y0)) {
        const Mapping sx{xlo, xhi, plot.x.scale, r.x0, r.x1}, sy{ylo, yhi, y_scale, r.y1, r.y0};
        const std::vector<ImVec2> pre = data_samples(sx, sy);
        if (legend_corner(r, legend_w, legend_h, inset, pre).second > 0) {
            double top = -std::numeric_limits<double>::infinity();  // the highest datum under the corner
            const float cx0 = r.x1 - 2 * inset - legend_w;
            for (const Series& s : plot.series)
                for (std::size_t i = 0; i < std::min(s.x.size(), s.y.size()); ++i)
                    if (usable(s.x[i], sx.scale) && std::isfinite(s.y[i]) && s.y[i] <= yhi &&
                        sx(s.x[i]) >= cx0)
                        top = std::max(top, s.y[i]);
            const double h = r.y1 - r.y0, free = legend_h + 3 * inset;
            if (std::isfinite(top) && top > ylo) {
                const double want = ylo + (top - ylo) * h / (h - free);
                const ChosenTicks yc =
                    choose_linear(ylo, std::max(yhi, want), !plot.y.min, true,
                                  std::max(3, static_cast<int>((r.y1 - r.y0) / (2 * fs))), y_fits);
                yv = yc.values;
                ylo = yc.lo;
                yhi = yc.hi;
            }
        }
    }
    const Mapping mx{xlo, xhi, plot.x.scale, r.x0, r.x1};
    const Mapping my{ylo, yhi, y_scale, r.y1, r.y0};
    const std::vector<ImVec2> samples = data_samples(mx, my);

    list.AddRectFilled(ImVec2(r.x0, r.y0), ImVec2(r.x1, r.y1), IM_COL32(255, 255, 255, 255));
    {
        const std::vector<LabelSpan> spans = x_spans(xc.values, xlo, xhi, x_exponent);
        for (std::size_t k = 0; k < xc.values.size(); ++k) {
            const float px = std::round(mx(xc.values[k])) + 0.5f;
            const std::string label = label_of(xc.values[k], x_exponent);
            list.AddLine(ImVec2(px, r.y0), ImVec2(px, r.y1), kGrid, u);
            list.AddLine(ImVec2(px, r.y1), ImVec2(px, r.y1 + 4 * u), kInk, u);
            drawn.x_tick_boxes.push_back(draw_text(
                list, font, fs, ImVec2(0.5f * (spans[k].lo + spans[k].hi), r.y1 + 5 * u), label, 0.5f, 0.0f));
            drawn.x_ticks.push_back(label);
        }
    }
    for (double t : yv) {
        const float py = std::round(my(t)) + 0.5f;
        list.AddLine(ImVec2(r.x0, py), ImVec2(r.x1, py), kGrid, u);
        list.AddLine(ImVec2(r.x0 - 4 * u, py), ImVec2(r.x0, py), kInk, u);
        if (layout.y_tick_labels) {
            drawn.y_tick_boxes.push_back(
                draw_text(list, font, fs, ImVec2(r.x0 - 6 * u, py), tick_label(t), 1.0f, 0.5f));
            drawn.y_ticks.push_back(tick_label(t));
        }
    }

    // Series, clipped to the data area.
    list.PushClipRect(ImVec2(r.x0, r.y0), ImVec2(r.x1 + 1, r.y1 + 1), true);
    std::size_t auto_colour = 0;
    struct LegendEntry {
        std::string label;
        ImU32 colour;
        bool dashed;
    };
    std::vector<LegendEntry> legend;
    struct OffScale {
        ImVec2 at;
        int side_x, side_y;  // -1 below the range, +1 above, 0 inside
        ImU32 colour;
    };
    std::vector<OffScale> off_scale;
    for (const Series& s : plot.series) {
        const std::uint32_t rgb = s.colour != 0 ? s.colour : series_colour(auto_colour++);
        const ImU32 col = to_imu32(rgb);
        std::vector<ImVec2> run;
        auto flush = [&] {
            // A point alone between gaps (empty slices) makes no line: a dot, or it would vanish.
            if (s.line && run.size() == 1 && !s.markers) list.AddCircleFilled(run[0], 2.0f * u, col, 8);
            if (s.line && run.size() >= 2) {
                if (s.dashed) {
                    for (std::size_t k = 0; k + 1 < run.size(); k += 2)
                        list.AddLine(run[k], run[k + 1], col, 1.5f * u);
                } else {
                    list.AddPolyline(run.data(), static_cast<int>(run.size()), col, ImDrawFlags_None,
                                     1.5f * u);
                }
            }
            run.clear();
        };
        const std::size_t n = std::min(s.x.size(), s.y.size());
        for (std::size_t i = 0; i < n; ++i) {
            if (!usable(s.x[i], mx.scale) || !usable(s.y[i], my.scale)) {
                flush();
                continue;
            }
            const ImVec2 p(mx(s.x[i]), my(s.y[i]));
            run.push_back(p);
            if (i < s.y_err.size() && std::isfinite(s.y_err[i]) && s.y_err[i] > 0) {
                // The bar is clipped to the data area; on a log axis its lower end may leave it.
                const double lo = s.y[i] - s.y_err[i], hi = s.y[i] + s.y_err[i];
                const float top = my(hi), bottom = usable(lo, my.scale) ? my(lo) : r.y1 + 1;
                list.AddLine(ImVec2(p.x, top), ImVec2(p.x, bottom), col, u);
                list.AddLine(ImVec2(p.x - 2 * u, top), ImVec2(p.x + 3 * u, top), col, u);
                list.AddLine(ImVec2(p.x - 2 * u, bottom), ImVec2(p.x + 3 * u, bottom), col, u);
            }
            if (s.markers) list.AddCircleFilled(p, 2.5f * u, col, 8);
            // Beyond the axis range, autoscaled (a point that carries little weight) or fixed (a
            // run file's or the panel's own limit): marked at the edge. A model curve is not data.
            if (s.reference) continue;
            const int side_x = s.x[i] < xlo ? -1 : s.x[i] > xhi ? 1 : 0;
            const int side_y = layout.y_range ? 0 : s.y[i] < ylo ? -1 : s.y[i] > yhi ? 1 : 0;
            if (side_x != 0 || side_y != 0) off_scale.push_back({p, side_x, side_y, col});
        }
        flush();
        if (!s.label.empty()) legend.push_back({s.label, col, s.line && s.dashed});
    }
    if (legend.size() < 2) legend.clear();  // one series: the axis label names it
    list.PopClipRect();
    // Off-scale points: a small triangle inside the frame at the edge they left by, pointing out;
    // one for points that would be drawn on top of each other (a run of tail bins off a fixed end).
    std::vector<ImVec2> marked;
    for (const OffScale& m : off_scale) {
        const float x = m.side_x < 0   ? r.x0 + u
                        : m.side_x > 0 ? r.x1 - u
                                       : std::clamp(m.at.x, r.x0 + 5 * u, r.x1 - 5 * u);
        const float y = m.side_y > 0   ? r.y0 + u
                        : m.side_y < 0 ? r.y1 - u
                                       : std::clamp(m.at.y, r.y0 + 5 * u, r.y1 - 5 * u);
        if (std::any_of(marked.begin(), marked.end(),
                        [&](ImVec2 q) { return std::fabs(q.x - x) < 4 * u && std::fabs(q.y - y) < 4 * u; }))
            continue;
        marked.push_back(ImVec2(x, y));
        const float dx = static_cast<float>(m.side_x) * u,
                    dy = static_cast<float>(-m.side_y) * u;  // pixel rows grow down
        if (m.side_x != 0) {                                 // the tip on the edge, the base 6 px inside
            list.AddTriangleFilled(ImVec2(x, y), ImVec2(x - 6 * dx, y - 4 * u), ImVec2(x - 6 * dx, y + 4 * u),
                                   m.colour);
        } else {
            list.AddTriangleFilled(ImVec2(x, y), ImVec2(x - 4 * u, y - 6 * dy), ImVec2(x + 4 * u, y - 6 * dy),
                                   m.colour);
        }
    }
    drawn.off_scale = static_cast<int>(off_scale.size());
    list.AddRect(ImVec2(r.x0, r.y0), ImVec2(r.x1 + 1, r.y1 + 1), kInk, 0.0f, 0, u);

    // Axis labels and title, each cut with "..." where it does not fit its room.
    float below = r.y1 + 6 * u + fs;  // the first free row under the x tick labels
    // Labels in units of a power of ten say so after the quantity, before its unit: "P_yy x1e-1
    // (mv0^2/sigma^2)" (on the first line when the label wraps).
    std::string x_label = plot.x.label;
    if (x_exponent != 0) {
        const std::string factor = " x1e" + std::to_string(x_exponent);
        const std::size_t unit = x_label.find(" (");
        x_label = unit == std::string::npos ? x_label + factor : x_label.insert(unit, factor);
    }
    if (!x_label.empty()) {
        const auto [lo, hi] = layout.x_label_room.value_or(std::make_pair(r.x0, r.x1));
        const float room = hi - lo;
        std::vector<std::string> lines{x_label};
        if (layout.x_label_room && text_width(x_label) > room) {
            // Wrapped onto the lines there are; the last one cut when more would be needed.
            lines = wrap_words(x_label, room, text_width);
            const auto most = static_cast<std::size_t>(std::max(layout.x_label_lines, 1));
            if (lines.size() > most) {
                lines.resize(most);
                lines.back() = cut_with_ellipsis(lines.back(), room, text_width);
            }
        }
        for (std::string& line : lines) line = ellipsized(line, room, text_width);
        const auto n = static_cast<float>(lines.size());
        list.PushClipRect(ImVec2(lo, r.y1), ImVec2(hi, r.y1 + 8 * u + (n + 1) * fs), true);
        for (std::size_t k = 0; k < lines.size(); ++k) {
            const float w = text_width(lines[k]);
            const float x = layout.x_label_room
                                ? std::max(lo + 0.5f * w, std::min(0.5f * (r.x0 + r.x1), hi - 0.5f * w))
                                : 0.5f * (r.x0 + r.x1);
            drawn.x_label_boxes.push_back(draw_text(list, font, fs,
                                                    ImVec2(x, r.y1 + 6 * u + fs * static_cast<float>(k + 1)),
                                                    lines[k], 0.5f, 0.0f));
        }
        list.PopClipRect();
        below += fs * n;
    }
    std::string top = plot.title;
    if (!plot.y.label.empty() && !layout.y_range)
        top = top.empty() ? plot.y.label : top + ": " + plot.y.label;
    const float title_room = r.x1 - r.x0 + u;
    top = ellipsized(top, title_room, text_width);
    if (!top.empty())
        drawn.title_box = draw_text(list, font, fs, ImVec2(r.x0, r.y0 - 3 * u), top, 0.0f, 1.0f);
    // What the panel averages over, right-aligned on the title row when it fits beside the title.
    if (!plot.span.empty()) {
        const float used = top.empty() ? 0.0f : text_width(top) + 2 * fs;
        // With the run's path shortened from the left (".../default") if that makes it fit.
        const std::string span = shortened_paths(
            plot.span, [&](const std::string& t) { return used + text_width(t) <= title_room; });
        if (used + text_width(span) <= title_room) {
            drawn.span_box = draw_text(list, font, fs, ImVec2(r.x1 + u, r.y0 - 3 * u), span, 1.0f, 1.0f);
            drawn.span_shown = true;
        }
    }

    // Legend in the corner that covers the fewest data, or under the x label when the panel is too
    // narrow for it.
    auto swatch = [&](float x0, float x1, float y, const LegendEntry& e) {
        if (e.dashed) {
            for (float x = x0; x < x1; x += 6 * u)
                list.AddLine(ImVec2(x, y), ImVec2(std::min(x + 3 * u, x1), y), e.colour, 2.0f * u);
        } else {
            list.AddLine(ImVec2(x0, y), ImVec2(x1, y), e.colour, 2.0f * u);
        }
    };
    // Inside: swatches 14 px long, or 10 px and closer to the frame in a narrow panel (P_yy's).
    const float w = legend_text_w;
    if (!legend.empty() && legend_inside) {
        const auto [box, covers] = legend_corner(r, legend_w, legend_h, inset, samples);
        list.AddRectFilled(ImVec2(box.x0, box.y0), ImVec2(box.x1, box.y1), IM_COL32(255, 255, 255, 220));
        list.AddRect(ImVec2(box.x0, box.y0), ImVec2(box.x1, box.y1), IM_COL32(160, 160, 160, 255), 0.0f, 0,
                     u);
        float y = box.y0 + 2 * u;
        for (const LegendEntry& e : legend) {
            swatch(box.x0 + 4 * u, box.x0 + 4 * u + swatch_w, y + 0.5f * line_h, e);
            list.AddText(font, fs, ImVec2(box.x0 + swatch_w + 7 * u, y + u), kInk, e.label.c_str());
            y += line_h;
        }
        drawn.legend_entries = static_cast<int>(legend.size());
        drawn.legend_box = box;
        drawn.legend_covers = covers;
    } else if (!legend.empty() && layout.x_label_room) {
        // Short swatches, one entry a line, inside the label room and above the frame's bottom.
        const auto [lo, hi] = *layout.x_label_room;
        const float below_h = fs + u;
        const bool fits = lo + 13 * u + w <= hi &&
                          below + 4 * u + below_h * static_cast<float>(legend.size()) <= layout.bottom;
        if (fits) {
            float y = below + 4 * u;
            for (const LegendEntry& e : legend) {
                swatch(lo + u, lo + 11 * u, y + 0.5f * below_h, e);
                list.AddText(font, fs, ImVec2(lo + 13 * u, y), kInk, e.label.c_str());
                y += below_h;
            }
            drawn.legend_entries = static_cast<int>(legend.size());
            drawn.legend_below = true;
            drawn.legend_box = {lo, below + 4 * u, lo + 13 * u + w, y};
        }
    }
    return drawn;
}

}  // namespace vg::render
