#pragma once
// A finite-amplitude sinusoidal wall, y_w(t) = rest + A sin(2 pi f t + phase), and the exact time a
// disk in free flight (straight or parabolic) first meets it. Pure functions.
//
// The contact time is the first root of the gap f(t) = side (y_p(t) - y_w(t)) - radius, where
// side = +1 for a floor (gas above) and -1 for a ceiling. It is found by conservative advancement:
// over a step dt the gap cannot shrink by more than (|v_p| + V_w) dt + g dt^2 / 2, with
// V_w = 2 pi f A the peak wall speed, so stepping by the dt that makes this bound equal to the gap
// never jumps over a root; a second bound from the gap's curvature (|f''| <= g + A omega^2) takes
// large steps while the gap opens. Close to the root, a Newton step brackets it and bisection
// finishes to machine precision. A root is a collision only where the disk approaches the wall (f' < 0).

#include <cmath>
#include <numbers>

#include "engine/never.hpp"

namespace vg {

struct SinusoidalWall {
    double rest = 0.0;
    double amplitude = 0.0;
    double frequency = 0.0;
    double phase = 0.0;

    double omega() const { return 2.0 * std::numbers::pi * frequency; }
    double y(double t) const { return rest + amplitude * std::sin(omega() * t + phase); }
    double v(double t) const { return amplitude * omega() * std::cos(omega() * t + phase); }
    double peak_speed() const { return amplitude * omega(); }
};

// Disk centre at (t0, y0) moving with vy0, gravity g along -y. Returns the first contact time in
// (t0, t_limit], or kNever. A disk leaving the wall at t0 (gap 0, opening) is not re-hit at t0.
inline double sinusoidal_wall_time(double t0, double y0, double vy0, double g, double radius,
                                   const SinusoidalWall& w, double side, double t_limit) {
    auto gap = [&](double t) {
        const double dt = t - t0;
        return side * (y0 + vy0 * dt - 0.5 * g * dt * dt - w.y(t)) - radius;
    };
    auto rate = [&](double t) { return side * (vy0 - g * (t - t0) - w.v(t)); };
    const double vw = w.peak_speed();
    const double scale = 1.0 + std::abs(w.amplitude) + radius;
    const double near = 1e-9 * scale, tol = 1e-14 * scale;
    double t = t0;
    for (int step = 0; step < 1000000; ++step) {
        if (t > t_limit) return kNever;
        const double f = gap(t);
        if (f <= near) {
            const double fp = rate(t);
            // The gap cannot be resolved finer than the motion over one representable time step.
            const double tol_t = std::max(tol, 4.0 * std::abs(fp) * std::abs(t) * 2.3e-16);
            if (f <= tol_t && fp < 0.0) return t;
            // Newton from the safe side, then bisect the bracket [t, tn] if it overshot; only
            // where the gap is sure to keep closing, f'(t + s) <= fp + K s < 0 for s < |fp| / K,
            // so the bracket holds the first root and nothing before tn is skipped.
            const double curvature = g + w.amplitude * w.omega() * w.omega();
            if (fp < 0.0 && (t - f / fp) - t < -fp / curvature) {
                double tn = t - f / fp;
                if (!(tn > t)) return t;  // at the resolution of t already
                if (gap(tn) >= 0.0 && gap(tn) <= tol_t) return tn <= t_limit ? tn : kNever;
                double lo = t, hi = tn;
                if (gap(hi) > 0.0) {  // curvature: Newton fell short, keep advancing from there
                    t = tn;
                    continue;
                }
                for (int k = 0; k < 200 && hi - lo > 0.0; ++k) {
                    const double mid = 0.5 * (lo + hi);
                    if (mid <= lo || mid >= hi) break;
                    (gap(mid) > 0.0 ? lo : hi) = mid;
                }
                return lo <= t_limit ? lo : kNever;
            }
        }
        // Two safe steps, each a lower bound on the time to the next root; take the larger.
        // Speed bound: the gap closes at most at |v_p| + V_w (plus g dt^2 / 2 under gravity).
        const double lip = std::abs(vy0 - g * (t - t0)) + vw;
        const double fpos = std::max(f, tol);
        const double dt_speed = 2.0 * fpos / (lip + std::sqrt(lip * lip + 2.0 * g * fpos));
        // Curvature bound: f(t + dt) >= f + f' dt - K dt^2 / 2 with K = g + A omega^2; it takes big
        // steps where the gap is opening and Newton-like ones near a root.
        const double fp = rate(t);
        const double curv = g + w.amplitude * w.omega() * w.omega();
        const double dt_curv = (fp + std::sqrt(fp * fp + 2.0 * curv * fpos)) / curv;
        double dt = std::max(dt_speed, dt_curv);
        // Only an opening gap (just left the wall) gets here with f ~ 0: a few ulps of t are safe
        // and keep the clock moving where dt would round away.
        dt = std::max(dt, 8.0 * 2.3e-16 * std::max(std::abs(t), 1.0));
        t += dt;
    }
    return kNever;  // not reached in practice; the caller re-checks later
}

}  // namespace vg
