// Advancing in pieces of bounded work (app/interruptible_advance.hpp): the same trajectory as one
// advance_to, pieces of at most kEventsPerPiece events, a stop seen between two pieces, and a stop
// during start-up.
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
    whole.advance_to(300.0);
    int calls = 0;
    InterruptibleAdvance advance([&] { return ++calls < 0; });
    EXPECT_TRUE(advance.to(pieces, 300.0));
    EXPECT_GT(calls, 10) << "the test must cut the interval into many pieces";
    EXPECT_EQ(pieces.time(), 300.0);
    EXPECT_EQ(pieces.state_hash(), whole.state_hash());
    EXPECT_EQ(pieces.counters().events, whole.counters().events);
}

TEST(InterruptibleAdvance, AStopIsSeenWithinOnePieceOfEvents) {
    vg::World w(gas());
    // The stop arrives once 10^6 events are done; at most one piece more may follow.
    constexpr std::uint64_t kAt = 1000000;
    InterruptibleAdvance advance([&] { return w.counters().events >= kAt; });
    EXPECT_FALSE(advance.to(w, 1e6));
    EXPECT_LT(w.time(), 1e6);
    EXPECT_GE(w.counters().events, kAt);
    EXPECT_LE(w.counters().events, kAt + InterruptibleAdvance::kEventsPerPiece);
}

// The class of fault behind `--set gravity=1e10` ignoring SIGINT: pieces in simulated time, sized
// from a rate measured earlier, held billions of events once the clock slowed. Counted in events,
// a piece is bounded however little simulated time it spans.
TEST(InterruptibleAdvance, AStopIsSeenEvenWhenTheClockHardlyMoves) {
    vg::WorldDef d = gas();
    d.gravity = 1e8;  // the gas collapses onto the bottom wall: events crowd into tiny times
    vg::World w(d);
    std::uint64_t asked = 0;
    InterruptibleAdvance advance([&] { return ++asked > 20; });
    const std::uint64_t e0 = w.counters().events;
    EXPECT_FALSE(advance.to(w, 1e6));
    EXPECT_LE(w.counters().events - e0, 20 * InterruptibleAdvance::kEventsPerPiece);
}

TEST(WorldAdvance, AnEventBudgetCutsTheAdvanceWithoutChangingIt) {
    vg::World whole(gas()), pieces(gas());
    whole.advance_to(10.0);
    int calls = 0;
    while (!pieces.advance_to(10.0, 777)) ++calls;
    EXPECT_GT(calls, 10);
    EXPECT_EQ(pieces.time(), 10.0);
    EXPECT_EQ(pieces.state_hash(), whole.state_hash());
}

// Start-up (placement, cells, calendar) asks the stop callback too: a signal during a long
// placement ends it at once instead of after it.
TEST(WorldStart, AStopDuringPlacementThrowsStopped) {
    vg::WorldDef d = gas();
    d.species[0].count = 200000;
    int asked = 0;
    EXPECT_THROW(vg::World(d, [&] { return ++asked > 3; }), vg::Stopped);
    EXPECT_GT(asked, 3);
    EXPECT_NO_THROW(vg::World(gas(), [] { return false; }));
}
