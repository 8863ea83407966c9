#pragma once
// Advancing a World to a time in pieces of bounded work, so that a stop request (SIGINT, SIGTERM)
// takes effect within a fraction of a second whatever N: one sample interval of a big or clustered
// gas can hold 10^8 events, tens of seconds of wall time.
//
// World::advance_to(a) then advance_to(b) processes exactly the events of advance_to(b)
// (tests/engine/world_test.cpp pins it), so the pieces change neither the trajectory nor the times
// at which the caller samples.

#include <cstdint>
#include <functional>

#include "engine/world.hpp"

namespace vg::app {

class InterruptibleAdvance {
  public:
    // About 0.05-0.2 s of wall time at the engine's 1-5 million events per second.
    static constexpr double kEventsPerPiece = 200000.0;

    // `stop` is asked between pieces; `first_piece` is the simulated time of the first piece (a
    // guess on the short side: pieces grow by at most 2x from it, as the measured event rate allows).
    InterruptibleAdvance(std::function<bool()> stop, double first_piece);

    // Advances `world` to t (>= world.time()). Returns false if a stop was requested first: the
    // clock is then somewhere short of t, on a piece boundary.
    bool to(World& world, double t);

  private:
    std::function<bool()> stop_;
    double piece_;
};

// The first piece for `world`, meant to hold about 1% of kEventsPerPiece: a guess from the
// estimated collision rate N / (2 tau) with tau the start's mean free time (app/run/times.hpp), which a
// clustered gas exceeds many times, hence short.
double first_piece(const World& world);

// The next piece's length: as many events as kEventsPerPiece at the rate of the piece just done
// (`length` simulated time, `events` events), but no more than twice the `previous` length, so a
// rate measured over a few events cannot make one piece run away.
double next_piece(double previous, double length, std::uint64_t events);

}  // namespace vg::app
