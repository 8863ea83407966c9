#include "render/draw/axis_scale.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace vg::render {
namespace {

// Ticks k * step for k in [first, last]: counted from whole multiples, never accumulated.
struct Multiples {
    double first = 0.0, last = -1.0;
    double count() const { return last - first + 1.0; }
};

Multiples inside(double lo, double hi, double step) {
    return {std::ceil(lo / step - 1e-9), std::floor(hi / step + 1e-9)};
}

double quantile(std::vector<double> v, double q) {  // linear interpolation, v not empty
    std::sort(v.begin(), v.end());
    const double at = q * static_cast<double>(v.size() - 1);
    const auto k = static_cast<std::size_t>(std::floor(at));
    const double f = at - static_cast<double>(k);
    return k + 1 < v.size() ? v[k] + f * (v[k + 1] - v[k]) : v[k];
}

}  // namespace

AxisTicks nice_ticks(double lo, double hi, int min_count, int max_count, bool widen_lo, bool widen_hi) {
    AxisTicks t;
    t.lo = lo;
    t.hi = hi;
    if (!(hi > lo) || !std::isfinite(lo) || !std::isfinite(hi)) return t;
    min_count = std::max(min_count, 1);
    max_count = std::max(max_count, min_count);
    const double span = hi - lo;
    if (!std::isfinite(span)) return t;  // (-1e308..1e308)
    // Candidate steps from one giving about 4 max_count ticks up to one longer than the range.
    std::vector<double> steps;
    double decade = std::pow(10.0, std::floor(std::log10(span / (4.0 * max_count))));
    while (steps.empty() || steps.back() <= 2.0 * span) {
        for (double m : {1.0, 2.0, 5.0}) steps.push_back(m * decade);
        decade *= 10.0;
    }
    auto widened = [&](double step) {
        return Multiples{widen_lo ? std::floor(lo / step + 1e-9) : std::ceil(lo / step - 1e-9),
                         widen_hi ? std::ceil(hi / step - 1e-9) : std::floor(hi / step + 1e-9)};
    };
    auto fits = [&](const Multiples& m) { return m.count() >= min_count && m.count() <= max_count; };
    std::optional<std::pair<double, Multiples>> pick;
    for (double s : steps) {  // densest first
        if (fits(inside(lo, hi, s))) {
            pick = {s, inside(lo, hi, s)};
            break;
        }
    }
    if (!pick) {
        for (double s : steps) {
            if (fits(widened(s))) {
                pick = {s, widened(s)};
                break;
            }
        }
    }
    if (!pick) {
        for (double s : steps) {  // the fewest ticks that are still enough
            const Multiples m = widened(s);
            if (m.count() >= min_count && (!pick || m.count() < pick->second.count())) pick = {s, m};
        }
    }
    if (!pick) return t;
    const auto [step, m] = *pick;
    // A step below the rounding of the values (a range of a few ulps) makes no distinct ticks.
    if (m.first + 1.0 == m.first || !(m.count() <= 4.0 * max_count + 8.0)) return t;
    t.step = step;
    for (double k = m.first; k <= m.last; k += 1.0) {
        const double v = k * step;
        t.values.push_back(std::fabs(v) < 1e-9 * step ? 0.0 : v);
    }
    t.lo = std::min(lo, t.values.front());
    t.hi = std::max(hi, t.values.back());
    return t;
}

std::vector<LabelSpan> place_labels(const std::vector<float>& centres, const std::vector<float>& extents,
                                    float room_lo, float room_hi) {
    std::vector<LabelSpan> out;
    for (std::size_t k = 0; k < centres.size() && k < extents.size(); ++k) {
        const float half = 0.5f * extents[k];
        float c = centres[k];
        if (extents[k] <= room_hi - room_lo) c = std::clamp(c, room_lo + half, room_hi - half);
        out.push_back({c - half, c + half});
    }
    return out;
}

bool labels_collide(const std::vector<LabelSpan>& spans, float gap) {
    for (std::size_t k = 1; k < spans.size(); ++k)
        if (spans[k].lo - spans[k - 1].hi < gap) return true;
    return false;
}

std::vector<bool> carries_weight(const std::vector<double>& values, const std::vector<double>& weights) {
    const std::size_t n = values.size();
    std::vector<bool> keep(n, false);
    const bool weighted = weights.size() == n;
    auto weight = [&](std::size_t i) {
        return weighted && std::isfinite(weights[i]) ? std::max(weights[i], 0.0) : (weighted ? 0.0 : 1.0);
    };
    std::vector<double> w;
    for (std::size_t i = 0; i < n; ++i) {
        if (std::isfinite(values[i])) w.push_back(weight(i));
    }
    if (w.empty()) return keep;
    const double median = quantile(w, 0.5);
    std::vector<double> kept;
    for (std::size_t i = 0; i < n; ++i) {
        keep[i] = std::isfinite(values[i]) && weight(i) >= kMinWeightShare * median;
        if (keep[i]) kept.push_back(values[i]);
    }
    if (kept.size() < 4) return keep;
    const double q1 = quantile(kept, 0.25), q3 = quantile(kept, 0.75), iqr = q3 - q1;
    if (!(iqr > 0)) return keep;
    for (std::size_t i = 0; i < n; ++i) {
        const bool far = values[i] < q1 - 3.0 * iqr || values[i] > q3 + 3.0 * iqr;
        if (keep[i] && far && weight(i) < median) keep[i] = false;
    }
    return keep;
}

std::optional<std::pair<double, double>> weighted_extent(const std::vector<double>& values,
                                                         const std::vector<double>& weights) {
    const std::vector<bool> keep = carries_weight(values, weights);
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (std::size_t i = 0; i < values.size(); ++i) {
        if (!keep[i]) continue;
        lo = std::min(lo, values[i]);
        hi = std::max(hi, values[i]);
    }
    if (!(lo <= hi)) return std::nullopt;
    return std::make_pair(lo, hi);
}

}  // namespace vg::render
