// Inelastic collapse: detected and reported instead of spinning forever; the TC model avoids it.
#include <gtest/gtest.h>

#include <string>

#include "engine/world.hpp"

namespace {

vg::WorldDef collapsing_gas(double tc, double alpha = 0.3) {
    vg::WorldDef d;
    d.species[0].count = 1000;
    d.eta0 = 0.6;
    d.alpha_all = alpha;
    d.seed = 71;
    d.bottom.kind = d.top.kind = vg::WallKind::Periodic;
    d.initial.placement = vg::Placement::Lattice;
    d.engine.tc = tc;
    return d;
}

// The message of the collapse error, or "" if the gas ran `collisions` collisions.
std::string collapse_message(const vg::WorldDef& d, std::uint64_t collisions) {
    vg::World w(d);
    try {
        w.advance_collisions(collisions);
    } catch (const vg::EngineError& e) {
        return e.what();
    }
    return "";
}

}  // namespace

TEST(InelasticCollapse, DenseStronglyInelasticGasStopsWithACollapseError) {
    vg::World w(collapsing_gas(0.0));
    try {
        w.advance_collisions(20000000);
        FAIL() << "expected an inelastic collapse, ran " << w.counters().collisions << " collisions";
    } catch (const vg::EngineError& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find("inelastic collapse"), std::string::npos) << what;
        EXPECT_NE(what.find("engine.tc"), std::string::npos) << what;
    }
}

TEST(InelasticCollapse, TcModelKeepsTheSameGasRunning) {
    vg::World w(collapsing_gas(1e-4));
    EXPECT_NO_THROW(w.advance_collisions(2000000));
    EXPECT_GT(w.counters().tc_elastic, 0u);
    EXPECT_NO_THROW(w.validate());
}

// At alpha = 0 a pair leaves its collision with no normal relative velocity and meets again at once:
// the TC model does not prevent that collapse (measured: tc = 1e-4 to 0.1, eta = 0.1 to 0.6), so the
// message must not offer it, and says what does help (alpha > 0; 0.05 with the TC model ran).
TEST(InelasticCollapse, AtAlphaZeroTheMessageSaysRaiseAlphaNotEnableTheTcModel) {
    for (double tc : {1e-4, 1e-2}) {
        const std::string what = collapse_message(collapsing_gas(tc, 0.0), 2000000);
        ASSERT_NE(what.find("inelastic collapse"), std::string::npos) << "tc = " << tc << ": " << what;
        EXPECT_NE(what.find("raise alpha above 0"), std::string::npos) << what;
        EXPECT_EQ(what.find("engine.tc > 0"), std::string::npos) << "the TC model is already on: " << what;
    }
    // With TC off the message asks for both.
    const std::string off = collapse_message(collapsing_gas(0.0, 0.0), 2000000);
    EXPECT_NE(off.find("raise alpha above 0"), std::string::npos) << off;
    EXPECT_NE(off.find("engine.tc > 0"), std::string::npos) << off;
    // And what it suggests works: alpha = 0.05 with the TC model runs.
    EXPECT_EQ(collapse_message(collapsing_gas(1e-4, 0.05), 2000000), "");
}

// Found by testing unusual gases: a dilute vibrated gas at alpha = 0 with the TC model on stalls the
// clock (a pair stuck colliding at one instant) before the collapse guard's streak is reached, and
// the clock guard's message offered the TC model, already on, and not alpha > 0, the one thing that
// helps. It now gives the collapse guard's advice for the pair that stalled.
TEST(InelasticCollapse, StalledClockAtAlphaZeroAdvisesRaisingAlphaNotTheTcModelAlreadyOn) {
    vg::WorldDef d;
    d.species[0].count = 100;
    d.eta0 = 0.04;
    d.alpha_all = 0.0;
    d.engine.tc = 1e-4;
    vg::World w(d);
    try {
        w.advance_to(100.0);
        FAIL() << "expected the clock to stall, ran to t = " << w.time();
    } catch (const vg::EngineError& e) {
        const std::string what = e.what();
        ASSERT_NE(what.find("clock stopped"), std::string::npos) << what;
        EXPECT_NE(what.find("raise alpha above 0"), std::string::npos) << what;
        EXPECT_EQ(what.find("engine.tc > 0"), std::string::npos) << "the TC model is already on: " << what;
    }
}
