#include "app/interruptible_advance.hpp"

#include <algorithm>
#include <utility>

#include "app/run/times.hpp"

namespace vg::app {

double first_piece(const World& world) {
    const double tau = mean_free_time(world.definition());
    return 0.01 * InterruptibleAdvance::kEventsPerPiece * 2.0 * tau /
           static_cast<double>(std::max<std::size_t>(world.size(), 1));
}

double next_piece(double previous, double length, std::uint64_t events) {
    const double done = static_cast<double>(std::max<std::uint64_t>(events, 1));
    const double at_rate = length * InterruptibleAdvance::kEventsPerPiece / done;
    return std::min(at_rate, 2.0 * previous);
}

InterruptibleAdvance::InterruptibleAdvance(std::function<bool()> stop, double first_piece)
    : stop_(std::move(stop)), piece_(first_piece) {}

bool InterruptibleAdvance::to(World& world, double t) {
    while (world.time() < t) {
        if (stop_()) return false;
        const double t0 = world.time();
        const std::uint64_t e0 = world.counters().events;
        // A piece too short to move the clock (t0 + piece_ == t0 far into a run) would loop.
        double t_piece = std::min(t0 + piece_, t);
        if (!(t_piece > t0)) t_piece = t;
        world.advance_to(t_piece);
        piece_ = next_piece(piece_, t_piece - t0, world.counters().events - e0);
    }
    return true;
}

}  // namespace vg::app
