#include "app/interruptible_advance.hpp"

#include <utility>

namespace vg::app {

InterruptibleAdvance::InterruptibleAdvance(std::function<bool()> stop) : stop_(std::move(stop)) {}

bool InterruptibleAdvance::to(World& world, double t) {
    for (;;) {
        if (stop_()) return false;
        if (world.advance_to(t, kEventsPerPiece)) return true;
    }
}

}  // namespace vg::app
