// Inelastic collapse: detected and reported instead of spinning forever; the TC model avoids it.
#include <gtest/gtest.h>

#include "engine/world.hpp"

namespace {

vg::WorldDef collapsing_gas(double tc) {
    vg::WorldDef d;
    d.species[0].count = 1000;
    d.eta0 = 0.6;
    d.alpha_all = 0.3;
    d.seed = 71;
    d.bottom.kind = d.top.kind = vg::WallKind::Periodic;
    d.initial.placement = vg::Placement::Lattice;
    d.engine.tc = tc;
    return d;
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
