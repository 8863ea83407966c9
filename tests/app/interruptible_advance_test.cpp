// Advancing in pieces of bounded work (app/interruptible_advance.hpp): the same trajectory as one
// advance_to, pieces of about kEventsPerPiece events, and a stop seen between two pieces.
#include <gtest/gtest.h>

#include "app/interruptible_advance.hpp"
#include "engine/world.hpp"

namespace {

using vg::app::InterruptibleAdvance;

vg::WorldDef gas() {
    vg::WorldDef d;
    d.species[0].count = 2000;
    d.eta0 = 0.2;
    d.alpha_all = 0.9;
    d.seed = 3;
    d.bottom.kind = d.top.kind = vg::WallKind::Sawtooth;
    return d;
}

}  // namespace

TEST(InterruptibleAdvance, PiecesGiveTheTrajectoryOfOneAdvance) {
    vg::World whole(gas()), pieces(gas());
    whole.advance_to(30.0);
    int calls = 0;
    InterruptibleAdvance advance([&] { return ++calls < 0; }, 1e-6);
    EXPECT_TRUE(advance.to(pieces, 30.0));
    EXPECT_GT(calls, 10) << "the test must cut the interval into many pieces";
    EXPECT_EQ(pieces.time(), 30.0);
    EXPECT_EQ(pieces.state_hash(), whole.state_hash());
    EXPECT_EQ(pieces.counters().events, whole.counters().events);
}

TEST(InterruptibleAdvance, AStopIsSeenWithinAboutOnePieceOfEvents) {
    vg::World w(gas());
    // The stop arrives once 10^6 events are done; at most about one piece more may follow.
    constexpr std::uint64_t kAt = 1000000;
    InterruptibleAdvance advance([&] { return w.counters().events >= kAt; }, 1e-6);
    EXPECT_FALSE(advance.to(w, 1e6));
    EXPECT_LT(w.time(), 1e6);
    EXPECT_GE(w.counters().events, kAt);
    EXPECT_LT(w.counters().events,
              kAt + 2 * static_cast<std::uint64_t>(InterruptibleAdvance::kEventsPerPiece));
}

TEST(InterruptibleAdvance, NextPieceHoldsTheTargetEventsButAtMostDoubles) {
    const double k = InterruptibleAdvance::kEventsPerPiece;
    EXPECT_DOUBLE_EQ(vg::app::next_piece(1.0, 1.0, static_cast<std::uint64_t>(2 * k)), 0.5);
    EXPECT_DOUBLE_EQ(vg::app::next_piece(1.0, 1.0, 10), 2.0);
    EXPECT_DOUBLE_EQ(vg::app::next_piece(1.0, 0.5, 0), 2.0);  // no events: grow
}
