#include "app/run/progress.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <ostream>
#include <sstream>

namespace vg::app {
namespace {

// A time of any size in a few characters: a fixed "t=" of 1e300 printed 300 digits.
std::string short_number(double x) {
    std::ostringstream o;
    if (std::abs(x) < 1e6)
        o << std::fixed << std::setprecision(1) << x;
    else
        o << std::setprecision(3) << x;
    return o.str();
}

}  // namespace

std::string eta_text(double seconds) {
    if (!std::isfinite(seconds) || seconds > 365.0 * 86400.0) return "more than a year";
    std::ostringstream o;
    if (seconds >= 86400.0)
        o << std::fixed << std::setprecision(1) << seconds / 86400.0 << " days";
    else if (seconds >= 3600.0)
        o << std::fixed << std::setprecision(1) << seconds / 3600.0 << " h";
    else
        o << std::fixed << std::setprecision(0) << seconds << "s";
    return o.str();
}

Progress::Progress(std::ostream* out, ProgressMode mode, bool terminal, double interval)
    : out_(out), interval_(interval), t0_(std::chrono::steady_clock::now()), last_(t0_) {
    if (mode == ProgressMode::Auto) mode = terminal ? ProgressMode::Bar : ProgressMode::Lines;
    mode_ = out_ == nullptr ? ProgressMode::None : mode;
}

double Progress::elapsed() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count();
}

void Progress::update(const std::string& phase, double sim_time, std::uint64_t collisions, double fraction,
                      bool force) {
    if (mode_ == ProgressMode::None) return;
    const auto now = std::chrono::steady_clock::now();
    const double since = std::chrono::duration<double>(now - last_).count();
    const double every = mode_ == ProgressMode::Bar ? 0.2 : interval_;
    if (!force && since < every) return;
    const double rate = since > 0.0 ? static_cast<double>(collisions - last_collisions_) / since : 0.0;
    last_ = now;
    last_collisions_ = collisions;
    std::ostringstream line;
    line << std::fixed;
    if (mode_ == ProgressMode::Bar && fraction >= 0.0) {
        const int width = 30;
        const int filled = static_cast<int>(std::lround(std::clamp(fraction, 0.0, 1.0) * width));
        line << '[' << std::string(static_cast<std::size_t>(filled), '#')
             << std::string(static_cast<std::size_t>(width - filled), '.') << "] ";
    }
    line << phase << " t=" << short_number(sim_time) << " collisions=" << collisions
         << " rate=" << std::setprecision(0) << rate << "/s";
    if (fraction >= 0.0) {
        line << " " << std::setprecision(0) << 100.0 * fraction << "%";
        const double el = elapsed() - phase_start_;
        if (fraction > 0.0) line << " ETA " << eta_text(el * (1.0 - fraction) / fraction);
    }
    if (mode_ == ProgressMode::Bar) {
        *out_ << '\r' << line.str() << "\033[K" << std::flush;
    } else {
        *out_ << "vibrogas: " << line.str() << '\n' << std::flush;
    }
}

void Progress::finish() {
    if (mode_ == ProgressMode::Bar) *out_ << '\n' << std::flush;
}

}  // namespace vg::app
