// Live parameter changes (World::set_live_parameters, engine/live_parameters.hpp): applied at an
// event boundary, they keep the system valid (full validation: no overlap, every disk in its cell,
// a consistent calendar), keep the energy account E(t) - E(0) = injected + driven - dissipated
// (+ the potential energy a gravity change gives at once), take effect, and are deterministic.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "engine/live_parameters.hpp"
#include "engine/world.hpp"

namespace {

vg::WorldDef vibrated_gas(double alpha, std::uint64_t seed = 7) {
    vg::WorldDef d;
    d.species[0].count = 300;
    d.eta0 = 0.08;
    d.alpha_all = alpha;
    d.seed = seed;
    return d;
}

double total_energy(const vg::World& w) {
    return w.kinetic_energy() + w.potential_energy();
}

// E(t) - E(0) - (injected + driven - dissipated), over the scale of the energy exchanged.
double account_residual(const vg::World& w, double e0, double changes) {
    const vg::Counters& c = w.counters();
    const double account = c.energy_injected + c.energy_driven - c.energy_dissipated + changes;
    return (total_energy(w) - e0 - account) / (c.energy_exchanged + c.energy_dissipated);
}

TEST(LiveParameters, AnAlphaChangeMidRunKeepsTheWorldValidAndTheEnergyAccountAcrossIt) {
    vg::World w(vibrated_gas(0.9));
    const double e0 = total_energy(w);
    w.advance_to(30.0);
    const double ke_before = w.kinetic_energy();
    const vg::Counters before = w.counters();
    vg::LiveParameters p = w.live_parameters();
    p.alpha = {0.5};
    w.set_live_parameters(p);
    EXPECT_EQ(w.counters().validations, before.validations + 1);  // validated in full at the change
    EXPECT_DOUBLE_EQ(w.kinetic_energy(), ke_before);              // a change is not a kick
    EXPECT_EQ(w.definition().alpha[0], 0.5);
    w.advance_to(60.0);
    w.validate();
    EXPECT_LT(std::abs(account_residual(w, e0, 0.0)), 1e-10);
    // Eq. (1): a pair loses (1 - alpha^2) / 4 m (g.n)^2; at alpha = 0.5 that is over 3 times as much per
    // collision as at 0.9, so the loss per collision after the change must at least double.
    const vg::Counters& after = w.counters();
    const double loss_before = before.energy_dissipated / static_cast<double>(before.collisions);
    const double loss_after = (after.energy_dissipated - before.energy_dissipated) /
                              static_cast<double>(after.collisions - before.collisions);
    EXPECT_GT(loss_after / (w.kinetic_energy() / 300.0), 2.0 * loss_before / (ke_before / 300.0));
}

TEST(LiveParameters, TheSameChangeAtTheSameTimeGivesTheSameBits) {
    vg::World a(vibrated_gas(0.8)), b(vibrated_gas(0.8));
    for (vg::World* w : {&a, &b}) {
        w->advance_to(10.0);
        vg::LiveParameters p = w->live_parameters();
        p.alpha = {0.6};
        p.bottom.kind = vg::WallKind::Thermal;
        p.bottom.temperature = 2.0;
        w->set_live_parameters(p);
        w->advance_to(25.0);
    }
    EXPECT_EQ(a.state_hash(), b.state_hash());
}

TEST(LiveParameters, WallKindsAndDrivingChangeInPlaceAndTheAccountHolds) {
    vg::World w(vibrated_gas(0.9));
    const double e0 = total_energy(w);
    w.advance_to(10.0);
    vg::LiveParameters p = w.live_parameters();
    p.bottom.kind = vg::WallKind::Thermal;
    p.top.kind = vg::WallKind::Elastic;
    w.set_live_parameters(p);
    w.advance_to(20.0);
    w.validate();
    const double driven_off = w.counters().energy_driven;
    EXPECT_EQ(driven_off, 0.0);
    p.driving.kind = vg::Driving::WhiteNoise;
    p.driving.strength = 0.5;
    w.set_live_parameters(p);
    w.advance_to(30.0);
    EXPECT_GT(w.counters().kicks, 0u);  // kicks start once driving is on
    p.driving.kind = vg::Driving::None;
    w.set_live_parameters(p);
    const std::uint64_t kicks = w.counters().kicks;
    w.advance_to(40.0);
    EXPECT_EQ(w.counters().kicks, kicks);  // and stop when it is off
    w.validate();
    EXPECT_LT(std::abs(account_residual(w, e0, 0.0)), 1e-10);
}

TEST(LiveParameters, AGravityChangeGivesPotentialEnergyAtOnceAndTheAccountHoldsWithIt) {
    vg::World w(vibrated_gas(0.9));
    const double e0 = total_energy(w);
    w.advance_to(10.0);
    const double ke = w.kinetic_energy();
    double mass_height = 0.0;  // sum m y: the potential energy per unit g
    for (const vg::Vec2& r : w.snapshot().position) mass_height += r.y;
    vg::LiveParameters p = w.live_parameters();
    p.gravity = 0.05;
    const double before = w.potential_energy();
    w.set_live_parameters(p);
    EXPECT_DOUBLE_EQ(w.kinetic_energy(), ke);
    EXPECT_NEAR(w.potential_energy() - before, 0.05 * mass_height, 1e-9 * mass_height);
    const double changes = w.potential_energy() - before;
    w.advance_to(30.0);
    w.validate();
    EXPECT_LT(std::abs(account_residual(w, e0, changes)), 1e-9);
}

TEST(LiveParameters, ChangesThatNeedANewWorldAreRefusedAndLeaveItUnchanged) {
    vg::World w(vibrated_gas(0.9));
    w.advance_to(5.0);
    const std::uint64_t hash = w.state_hash();
    vg::LiveParameters p = w.live_parameters();
    p.bottom.kind = vg::WallKind::Sinusoidal;  // its reach sizes the cell grid
    p.bottom.amplitude = 1.0;
    p.bottom.frequency = 1.0;
    EXPECT_THROW(w.set_live_parameters(p), std::invalid_argument);
    p = w.live_parameters();
    p.alpha = {1.5};  // check(): alpha in [0, 1]
    EXPECT_THROW(w.set_live_parameters(p), std::invalid_argument);
    p = w.live_parameters();
    p.alpha = {0.9, 0.9};  // not 1 x 1
    EXPECT_THROW(w.set_live_parameters(p), std::invalid_argument);
    EXPECT_EQ(w.state_hash(), hash);
    EXPECT_EQ(w.definition().bottom.kind, vg::WallKind::Sawtooth);
}

}  // namespace
