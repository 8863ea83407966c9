#pragma once
// SIGINT, SIGTERM and SIGHUP (a closed terminal, a dropped SSH session) as a request to stop: while a
// StopSignal is alive, the first such signal is recorded instead of killing the process, so a command can
// finish its current step, leave only complete files behind, and exit with 128 + signal. The handler can only
// set a flag, so the flag is the one process-wide variable of the program (a signal handler has nowhere else
// to write).

#include <csignal>

namespace vg::app {

class StopSignal {
  public:
    StopSignal();   // installs the handlers and clears any earlier request
    ~StopSignal();  // restores the previous handlers
    StopSignal(const StopSignal&) = delete;
    StopSignal& operator=(const StopSignal&) = delete;

    bool requested() const;  // a signal arrived since construction
    int signal() const;      // which one (0 if none)

  private:
    struct sigaction old_int_ {
    }, old_term_{}, old_hup_{};
};

}  // namespace vg::app
