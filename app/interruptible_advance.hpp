#pragma once
// Advancing a World to a time in pieces of bounded work, so that a stop request (SIGINT, SIGTERM,
// SIGHUP) takes effect within a fraction of a second whatever the parameters: the pieces are
// counted in events (World::advance_to(t, max_events)), not in simulated time, so a gas whose clock
// hardly moves (gravity = 1e10: 10^8 events per unit time) is stopped as fast as a dilute one.
//
// Repeated World::advance_to(t, k) calls process exactly the events of one advance_to(t)
// (tests/app/interruptible_advance_test.cpp pins it), so the pieces change neither the trajectory
// nor the times at which the caller samples.

#include <cstdint>
#include <functional>

#include "engine/world.hpp"

namespace vg::app {

class InterruptibleAdvance {
  public:
    // About 0.01-0.1 s of wall time at the engine's 0.5-5 million events per second.
    static constexpr std::uint64_t kEventsPerPiece = 50000;

    // `stop` is asked between pieces.
    explicit InterruptibleAdvance(std::function<bool()> stop);

    // Advances `world` to t (>= world.time()). Returns false if a stop was requested first: the
    // clock is then somewhere short of t, at the last event done.
    bool to(World& world, double t);

  private:
    std::function<bool()> stop_;
};

}  // namespace vg::app
