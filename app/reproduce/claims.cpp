#include "app/reproduce/claims.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "app/compare/statistics.hpp"

namespace vg::app::reproduce {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

bool usable(const Profile& p, std::size_t i) {
    return i < p.value.size() && std::isfinite(p.value[i]) && std::isfinite(p.y[i]);
}

double err_at(const Profile& p, std::size_t i) {
    return i < p.error.size() && std::isfinite(p.error[i]) ? p.error[i] : 0.0;
}

Claim make(bool passed, std::string quantity, std::string threshold, std::string measured) {
    Claim c;
    c.passed = passed;
    c.quantity = std::move(quantity);
    c.threshold = std::move(threshold);
    c.measured = std::move(measured);
    return c;
}

// The excess rms about the mean over [lo, hi], relative to the mean, of the profile pooled into
// slabs of 0.1 L (weighted means with their errors): single slices scatter more than their error
// bars say when those come from a few replicas, slabs of five slices much less.
double relative_spread(const Profile& p, double lo, double hi) {
    std::vector<double> v, e;
    double sum = 0;
    const int slabs = std::max(1, static_cast<int>(std::lround((hi - lo) / 0.1)));
    const double width = (hi - lo) / slabs;
    for (int k = 0; k < slabs; ++k) {
        const MeanError m = region_mean(p, lo + k * width, lo + (k + 1) * width - 1e-12);
        if (!std::isfinite(m.mean)) continue;
        v.push_back(m.mean);
        e.push_back(std::isfinite(m.error) ? m.error : 0.0);
        sum += m.mean;
    }
    if (v.size() < 2 || sum == 0) return kNaN;
    const double mean = sum / static_cast<double>(v.size());
    for (double& x : v) x -= mean;
    return excess_rms(v, e) / std::fabs(mean);
}

}  // namespace

std::string num(double v) {
    if (std::isnan(v)) return "nan";
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.4g", v);
    return buf;
}

MeanError region_mean(const Profile& p, double lo, double hi) {
    double sw = 0, swx = 0, n = 0, sx = 0;
    bool weighted = true;
    for (std::size_t i = 0; i < p.y.size(); ++i) {
        if (!usable(p, i) || p.y[i] < lo || p.y[i] > hi) continue;
        const double e = err_at(p, i);
        if (e <= 0) weighted = false;
        n += 1;
        sx += p.value[i];
        if (e > 0) {
            sw += 1 / (e * e);
            swx += p.value[i] / (e * e);
        }
    }
    if (n == 0) return {kNaN, kNaN};
    if (weighted && sw > 0) return {swx / sw, std::sqrt(1 / sw)};
    return {sx / n, kNaN};
}

Claim check_above(const Profile& a, const Profile& b, double lo, double hi, double sigmas,
                  const std::string& a_name, const std::string& b_name) {
    Profile d;
    double worst = std::numeric_limits<double>::infinity(), worst_y = kNaN;
    for (std::size_t i = 0; i < a.y.size() && i < b.y.size(); ++i) {
        if (!usable(a, i) || !usable(b, i) || a.y[i] < lo || a.y[i] > hi) continue;
        const double e = std::hypot(err_at(a, i), err_at(b, i));
        const double diff = a.value[i] - b.value[i];
        d.y.push_back(a.y[i]);
        d.value.push_back(diff);
        d.error.push_back(e);
        const double score = e > 0 ? diff / e : (diff > 0 ? 1e300 : (diff < 0 ? -1e300 : 0.0));
        if (score < worst) {
            worst = score;
            worst_y = a.y[i];
        }
    }
    const MeanError pooled = region_mean(d, lo, hi);
    const double pooled_z = pooled.error > 0 ? pooled.mean / pooled.error : (pooled.mean > 0 ? 1e300 : 0.0);
    const bool ok = !d.y.empty() && worst > -sigmas && pooled_z > sigmas;
    return make(ok,
                a_name + " - " + b_name + " at each of " + std::to_string(d.y.size()) + " heights in [" +
                    num(lo) + ", " + num(hi) + "] L, and pooled",
                "every point > -" + num(sigmas) + " sigma, pooled > +" + num(sigmas) + " sigma",
                "lowest point " + num(worst) + " sigma at y/L = " + num(worst_y) + "; pooled " +
                    num(pooled.mean) + " = " + num(pooled_z) + " sigma");
}

Claim check_walls_vs_middle(const Profile& p, double wall, double mid_lo, double mid_hi, double sigmas,
                            int sign, const std::string& name) {
    Profile walls = p;  // the points of both outer layers
    Profile outer;
    for (std::size_t i = 0; i < p.y.size(); ++i) {
        if (!usable(p, i) || (p.y[i] >= wall && p.y[i] <= 1 - wall)) continue;
        outer.y.push_back(0.0);
        outer.value.push_back(p.value[i]);
        outer.error.push_back(err_at(p, i));
    }
    const MeanError w = region_mean(outer, 0, 0);
    const MeanError m = region_mean(p, mid_lo, mid_hi);
    const double e =
        std::hypot(std::isfinite(w.error) ? w.error : 0.0, std::isfinite(m.error) ? m.error : 0.0);
    const double diff = w.mean - m.mean;
    const double z = e > 0 ? diff / e : (diff > 0 ? 1e300 : (diff < 0 ? -1e300 : 0.0));
    const bool ok = std::isfinite(diff) && (sign > 0 ? z > sigmas : z < -sigmas);
    return make(
        ok,
        name + " in the outer " + num(wall) + " L of each wall minus " + name + " in [" + num(mid_lo) + ", " +
            num(mid_hi) + "] L",
        sign > 0 ? "difference > +" + num(sigmas) + " sigma" : "difference < -" + num(sigmas) + " sigma",
        "walls " + num(w.mean) + ", middle " + num(m.mean) + ": " + num(diff) + " = " + num(z) + " sigma");
}

Claim check_plateau(const Profile& p, double lo, double wall, double fraction, const std::string& name) {
    // Weighted straight line through the folded points with y' in [lo, 0.5].
    double sw = 0, sx = 0, sy = 0, sxx = 0, sxy = 0;
    Profile folded;
    for (std::size_t i = 0; i < p.y.size(); ++i) {
        if (!usable(p, i)) continue;
        const double yf = std::min(p.y[i], 1 - p.y[i]);
        folded.y.push_back(yf);
        folded.value.push_back(p.value[i]);
        folded.error.push_back(err_at(p, i));
        if (yf < lo) continue;
        const double e = err_at(p, i);
        const double wgt = e > 0 ? 1 / (e * e) : 1.0;
        sw += wgt;
        sx += wgt * yf;
        sy += wgt * p.value[i];
        sxx += wgt * yf * yf;
        sxy += wgt * yf * p.value[i];
    }
    const double det = sw * sxx - sx * sx;
    const double slope = det > 0 ? (sw * sxy - sx * sy) / det : kNaN;
    const double change = std::fabs(slope) * (0.5 - lo);
    const double step = std::fabs(region_mean(folded, 0, wall).mean - region_mean(folded, lo, 0.5).mean);
    const bool ok = std::isfinite(change) && step > 0 && change < fraction * step;
    return make(ok,
                "change of a straight line through the folded " + name + " over y'/L in [" + num(lo) +
                    ", 0.5], against the change from the walls (y'/L < " + num(wall) + ") to there",
                "line's change < " + num(fraction) + " x wall-to-middle change",
                "line's change " + num(change) + ", wall-to-middle change " + num(step));
}

double excess_rms(const std::vector<double>& residual, const std::vector<double>& error) {
    double r2 = 0, e2 = 0;
    int n = 0;
    for (std::size_t i = 0; i < residual.size(); ++i) {
        if (!std::isfinite(residual[i])) continue;
        r2 += residual[i] * residual[i];
        if (i < error.size() && std::isfinite(error[i])) e2 += error[i] * error[i];
        ++n;
    }
    if (n == 0) return kNaN;
    return std::sqrt(std::max(0.0, (r2 - e2) / n));
}

Claim check_flat(const Profile& p, double lo, double hi, double tolerance, const std::string& name,
                 bool flat) {
    const double s = relative_spread(p, lo, hi);
    return make(std::isfinite(s) && (flat ? s < tolerance : s > tolerance),
                "rms deviation of " + name +
                    " (slabs of 0.1 L) from its mean beyond the error bars, over the mean, y/L in [" +
                    num(lo) + ", " + num(hi) + "]",
                (flat ? "< " : "> ") + num(tolerance), num(s));
}

Claim check_less_flat(const Profile& p, const Profile& reference, double lo, double hi, double factor,
                      const std::string& name, const std::string& reference_name) {
    const double s = relative_spread(p, lo, hi), r = relative_spread(reference, lo, hi);
    return make(
        std::isfinite(s) && std::isfinite(r) && s > 0 && s > factor * r,
        "rms deviation (slabs of 0.1 L) from the mean beyond the error bars, over the mean, y/L in [" +
            num(lo) + ", " + num(hi) + "] of " + name + " and of " + reference_name,
        name + "'s > " + num(factor) + " x " + reference_name + "'s",
        name + " " + num(s) + ", " + reference_name + " " + num(r));
}

Claim check_between(double value, double lo, double hi, const std::string& name) {
    const bool ok = std::isfinite(value) && value >= lo && value <= hi;
    std::string rule;
    if (std::isinf(lo))
        rule = "<= " + num(hi);
    else if (std::isinf(hi))
        rule = ">= " + num(lo);
    else
        rule = "in [" + num(lo) + ", " + num(hi) + "]";
    return make(ok, name, rule, num(value));
}

Claim check_near(double value, double error, double target, double tolerance, double sigmas,
                 const std::string& name) {
    const double e = std::isfinite(error) ? error : 0.0;
    const double bound = tolerance + sigmas * e;
    const bool ok = std::isfinite(value) && std::fabs(value - target) <= bound;
    return make(ok, name + " against " + num(target),
                "|difference| <= " + num(tolerance) + " + " + num(sigmas) + " x error",
                num(value) + " +- " + num(error) + " (bound " + num(bound) + ")");
}

Claim check_all_close(const std::vector<double>& values, const std::vector<double>& errors, double tolerance,
                      double sigmas, const std::vector<std::string>& names) {
    double worst = 0;  // largest |difference| - bound
    std::string worst_pair = "-", list;
    bool ok = values.size() >= 2;
    for (std::size_t i = 0; i < values.size(); ++i) {
        list += (i ? ", " : "") + names.at(i) + " " + num(values[i]);
        for (std::size_t j = i + 1; j < values.size(); ++j) {
            const double ei = std::isfinite(errors.at(i)) ? errors[i] : 0.0;
            const double ej = std::isfinite(errors.at(j)) ? errors[j] : 0.0;
            const double excess =
                std::fabs(values[i] - values[j]) - (tolerance + sigmas * std::hypot(ei, ej));
            if (!std::isfinite(values[i]) || !std::isfinite(values[j]) || excess > 0) ok = false;
            if (!std::isfinite(excess) || excess > worst || worst_pair == "-") {
                worst = excess;
                worst_pair = names[i] + " vs " + names[j];
            }
        }
    }
    return make(ok, "every pair of " + std::to_string(values.size()) + " values",
                "|difference| <= " + num(tolerance) + " + " + num(sigmas) + " x combined error",
                list + "; closest to failing: " + worst_pair + " (" + num(worst) + " from the bound)");
}

Claim check_monotonic(const std::vector<double>& values, const std::vector<double>& errors, bool increasing,
                      double sigmas, const std::vector<std::string>& names) {
    bool ok = values.size() >= 2;
    std::string list;
    for (std::size_t k = 0; k < values.size(); ++k) {
        list += (k ? (increasing ? " < " : " > ") : "") + names.at(k) + " " + num(values[k]);
        if (k + 1 >= values.size()) continue;
        const double e0 = std::isfinite(errors.at(k)) ? errors[k] : 0.0;
        const double e1 = std::isfinite(errors.at(k + 1)) ? errors[k + 1] : 0.0;
        const double step = increasing ? values[k + 1] - values[k] : values[k] - values[k + 1];
        if (!(step > sigmas * std::hypot(e0, e1))) ok = false;
    }
    return make(ok,
                std::string(increasing ? "increasing" : "decreasing") + " order of " +
                    std::to_string(values.size()) + " values",
                "each step > " + num(sigmas) + " x combined error", list);
}

PaperComparison compare_with_paper(double value, double error, double dof, double paper, int paper_decimals,
                                   double level) {
    PaperComparison c{};
    const double rounding = std::pow(10.0, -paper_decimals) / std::sqrt(12.0);
    c.difference = value - paper;
    c.combined_error = std::hypot(std::isfinite(error) ? error : 0.0, rounding);
    c.z = c.difference / c.combined_error;
    c.p_value = std::isfinite(c.z) ? compare::two_sided_p(c.z, dof) : 0.0;
    c.passed = std::isfinite(value) && std::isfinite(error) && c.p_value >= level;
    return c;
}

double dip_ratio(const std::vector<double>& x, const std::vector<double>& y, double separation) {
    const std::size_t n = std::min(x.size(), y.size());
    if (n < 3) return 1.0;
    std::vector<double> s(n);
    for (std::size_t i = 0; i < n; ++i) {
        double sum = 0;
        int k = 0;
        for (std::size_t j = (i == 0 ? 0 : i - 1); j <= std::min(n - 1, i + 1); ++j) {
            if (!std::isfinite(y[j])) continue;
            sum += y[j];
            ++k;
        }
        s[i] = k ? sum / k : 0.0;
    }
    std::size_t first = 0;
    for (std::size_t i = 1; i < n; ++i)
        if (s[i] > s[first]) first = i;
    std::size_t second = n;
    for (std::size_t i = 1; i + 1 < n; ++i) {
        if (std::fabs(x[i] - x[first]) < separation) continue;
        if (s[i] < s[i - 1] || s[i] < s[i + 1]) continue;  // not a local maximum
        if (second == n || s[i] > s[second]) second = i;
    }
    if (second == n || s[second] <= 0) return 1.0;
    double low = s[first];
    for (std::size_t i = std::min(first, second); i <= std::max(first, second); ++i)
        low = std::min(low, s[i]);
    return low / std::min(s[first], s[second]);
}

MeanError band_sum(const std::vector<double>& x, const std::vector<double>& y, const std::vector<double>& e,
                   double lo, double hi) {
    double sum = 0, var = 0;
    for (std::size_t i = 0; i < x.size() && i < y.size(); ++i) {
        if (std::fabs(x[i]) < lo || std::fabs(x[i]) > hi || !std::isfinite(y[i])) continue;
        sum += y[i];
        if (i < e.size() && std::isfinite(e[i])) var += e[i] * e[i];
    }
    return {sum, std::sqrt(var)};
}

MeanError histogram_mean_std(const std::vector<double>& x, const std::vector<double>& y) {
    double w = 0, m = 0, m2 = 0;
    for (std::size_t i = 0; i < x.size() && i < y.size(); ++i) {
        if (!std::isfinite(y[i])) continue;
        w += y[i];
        m += y[i] * x[i];
        m2 += y[i] * x[i] * x[i];
    }
    if (w <= 0) return {kNaN, kNaN};
    m /= w;
    return {m, std::sqrt(std::max(0.0, m2 / w - m * m))};
}

LogLinearFit fit_log_linear(const std::vector<double>& x, const std::vector<double>& y,
                            const std::vector<double>& e, double lo, double hi, double max_rel_error) {
    double sw = 0, sx = 0, sy = 0, sxx = 0, sxy = 0;
    std::vector<double> xs, ls, ws;
    for (std::size_t i = 0; i < x.size() && i < y.size(); ++i) {
        if (x[i] < lo || x[i] > hi || !(y[i] > 0)) continue;
        const double rel = i < e.size() && std::isfinite(e[i]) ? e[i] / y[i] : 0.0;
        if (rel > max_rel_error) continue;
        const double w = rel > 0 ? 1 / (rel * rel) : 1.0;
        const double l = std::log(y[i]);
        xs.push_back(x[i]);
        ls.push_back(l);
        ws.push_back(w);
        sw += w;
        sx += w * x[i];
        sy += w * l;
        sxx += w * x[i] * x[i];
        sxy += w * x[i] * l;
    }
    LogLinearFit f{kNaN, kNaN, kNaN, 0};
    const double det = sw * sxx - sx * sx;
    if (xs.size() < 3 || !(det > 0)) return f;
    f.slope = (sw * sxy - sx * sy) / det;
    f.intercept = (sy - f.slope * sx) / sw;
    double r2 = 0;
    for (std::size_t i = 0; i < xs.size(); ++i)
        r2 += ws[i] * std::pow(ls[i] - f.intercept - f.slope * xs[i], 2);
    f.rms = std::sqrt(r2 / sw);
    f.points = static_cast<int>(xs.size());
    return f;
}

int decimals_of(const std::string& printed) {
    const auto dot = printed.find('.');
    return dot == std::string::npos ? 0 : static_cast<int>(printed.size() - dot - 1);
}

}  // namespace vg::app::reproduce
