#pragma once
// One progress line for a whole sweep on stderr: runs done / total, running, failed, and an ETA
// from the rate of the runs finished so far. Redrawn in place on a terminal (every 0.2 s), a plain
// line every `interval` seconds otherwise (a log), as `vibrogas run`'s own progress does. A failed
// run gets a line of its own with the reason. Workers report; only the thread that calls tick()
// (the sweep's main thread) draws the line.

#include <chrono>
#include <cstddef>
#include <iosfwd>
#include <mutex>
#include <string>

#include "app/run_file/run_file.hpp"

namespace vg::app {

class SweepProgress {
  public:
    // out may be null. total: the runs of this process; done_before: those already complete.
    SweepProgress(std::ostream* out, ProgressMode mode, bool terminal, double interval, std::size_t total,
                  std::size_t done_before, std::string label);

    void started();                                                              // a worker began a run
    void finished(bool ok, const std::string& name, const std::string& reason);  // ... ended it
    void tick(bool force = false);                                               // draws when due
    void finish();                                                               // ends the bar's line

  private:
    std::string line_locked() const;

    std::ostream* out_;
    ProgressMode mode_ = ProgressMode::None;
    double interval_;
    std::size_t total_, done_before_, done_ = 0, running_ = 0, failed_ = 0;
    std::string label_;
    std::chrono::steady_clock::time_point t0_, last_;
    mutable std::mutex mutex_;
};

}  // namespace vg::app
