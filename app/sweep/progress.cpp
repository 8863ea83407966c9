#include "app/sweep/progress.hpp"

#include <cmath>
#include <iomanip>
#include <ostream>
#include <sstream>

namespace vg::app {

SweepProgress::SweepProgress(std::ostream* out, ProgressMode mode, bool terminal, double interval,
                             std::size_t total, std::size_t done_before, std::string label)
    : out_(out),
      interval_(interval),
      total_(total),
      done_before_(done_before),
      label_(std::move(label)),
      t0_(std::chrono::steady_clock::now()),
      last_(t0_) {
    if (mode == ProgressMode::Auto) mode = terminal ? ProgressMode::Bar : ProgressMode::Lines;
    mode_ = out_ == nullptr ? ProgressMode::None : mode;
}

void SweepProgress::started() {
    const std::lock_guard lock(mutex_);
    ++running_;
}

void SweepProgress::finished(bool ok, const std::string& name, const std::string& reason) {
    const std::lock_guard lock(mutex_);
    --running_;
    ++done_;
    if (ok) return;
    ++failed_;
    if (mode_ == ProgressMode::None) return;
    if (mode_ == ProgressMode::Bar) *out_ << "\r\033[K";
    *out_ << "vibrogas sweep: " << name << " failed: " << reason << '\n' << std::flush;
}

std::string SweepProgress::line_locked() const {
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count();
    std::ostringstream line;
    line << label_ << "runs " << done_before_ + done_ << "/" << total_ << " done, " << running_
         << " running, " << failed_ << " failed";
    const std::size_t to_do = total_ - done_before_;
    // The rate of this session's finished runs, over all workers at once.
    if (done_ > 0 && done_ < to_do) {
        const double eta = elapsed / static_cast<double>(done_) * static_cast<double>(to_do - done_);
        line << ", ETA " << std::fixed << std::setprecision(0) << eta << " s";
    } else if (done_ < to_do) {
        line << ", ETA after the first run";
    }
    line << std::fixed << std::setprecision(0) << " (" << elapsed << " s)";
    return line.str();
}

void SweepProgress::tick(bool force) {
    const std::lock_guard lock(mutex_);
    if (mode_ == ProgressMode::None) return;
    const auto now = std::chrono::steady_clock::now();
    const double every = mode_ == ProgressMode::Bar ? 0.2 : interval_;
    if (!force && std::chrono::duration<double>(now - last_).count() < every) return;
    last_ = now;
    if (mode_ == ProgressMode::Bar)
        *out_ << '\r' << "vibrogas sweep: " << line_locked() << "\033[K" << std::flush;
    else
        *out_ << "vibrogas sweep: " << line_locked() << '\n' << std::flush;
}

void SweepProgress::finish() {
    const std::lock_guard lock(mutex_);
    if (mode_ == ProgressMode::Bar) *out_ << '\n' << std::flush;
}

}  // namespace vg::app
