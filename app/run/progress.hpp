#pragma once
// The progress of `vibrogas run` on stderr: a bar redrawn in place (a terminal) or a line every
// `interval` wall-clock seconds (a log), with the simulated time, collisions, rate and ETA.

#include <chrono>
#include <cstdint>
#include <iosfwd>
#include <string>

#include "app/run_file/run_file.hpp"

namespace vg::app {

// A remaining wall time as "42s", "3.5 h", "2.1 days" or "more than a year".
std::string eta_text(double seconds);

class Progress {
  public:
    // out may be null (no progress); Auto picks the bar on a terminal, lines otherwise.
    Progress(std::ostream* out, ProgressMode mode, bool terminal, double interval);
    double elapsed() const;  // wall-clock seconds since construction
    // fraction < 0: unknown (equilibration).
    void update(const std::string& phase, double sim_time, std::uint64_t collisions, double fraction,
                bool force = false);
    void begin_phase() { phase_start_ = elapsed(); }
    void finish();  // ends the bar's line

  private:
    std::ostream* out_;
    ProgressMode mode_ = ProgressMode::None;
    double interval_;
    std::chrono::steady_clock::time_point t0_, last_;
    std::uint64_t last_collisions_ = 0;
    double phase_start_ = 0.0;
};

}  // namespace vg::app
