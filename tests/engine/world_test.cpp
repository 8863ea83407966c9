// The World's event loop: exact conservation, no overlaps, determinism, counters.
#include <gtest/gtest.h>

#include <cmath>

#include "engine/world.hpp"
#include "tests/support/test_worlds.hpp"

namespace {

using vg::testing::periodic_gas;

struct Recorder : vg::EventObserver {
    std::uint64_t collisions = 0, walls = 0;
    double energy_loss = 0, wall_energy = 0;
    double last_time = 0;
    bool ordered = true;
    void on_collision(const vg::CollisionRecord& r) override {
        ++collisions;
        energy_loss += r.energy_loss;
        ordered = ordered && r.time >= last_time;
        last_time = r.time;
    }
    void on_wall(const vg::WallRecord& r) override {
        ++walls;
        wall_energy += r.energy_change;
        ordered = ordered && r.time >= last_time;
        last_time = r.time;
    }
};

}  // namespace

TEST(World, ElasticPeriodicGasConservesEnergyAndMomentumWithoutOverlap) {
    auto d = periodic_gas(400, 0.3, 1.0, 11);
    d.engine.validate_every = 20000;
    vg::World w(d);
    const double e0 = w.kinetic_energy();
    w.advance_collisions(200000);
    EXPECT_NEAR(w.kinetic_energy(), e0, 1e-10 * e0);
    EXPECT_NEAR(w.momentum().x, 0.0, 1e-12);
    EXPECT_NEAR(w.momentum().y, 0.0, 1e-12);
    EXPECT_NO_THROW(w.validate());
}

TEST(World, SameDefinitionAndSeedGiveBitIdenticalTrajectories) {
    auto d = periodic_gas(300, 0.2, 0.9, 5);
    d.bottom.kind = vg::WallKind::Sawtooth;
    d.top.kind = vg::WallKind::Thermal;
    vg::World a(d), b(d);
    a.advance_to(50.0);
    b.advance_to(50.0);
    EXPECT_EQ(a.state_hash(), b.state_hash());
    EXPECT_EQ(a.counters().collisions, b.counters().collisions);
    d.seed = 6;
    vg::World c(d);
    c.advance_to(50.0);
    EXPECT_NE(a.state_hash(), c.state_hash());
}

TEST(World, TakingSnapshotsDoesNotChangeTheTrajectory) {
    auto d = periodic_gas(200, 0.1, 0.9, 2);
    d.bottom.kind = d.top.kind = vg::WallKind::Sawtooth;
    vg::World a(d), b(d);
    vg::Snapshot s;
    for (int k = 1; k <= 100; ++k) {
        a.advance_to(0.5 * k);
        a.fill_snapshot(s);
    }
    b.advance_to(50.0);
    EXPECT_EQ(a.state_hash(), b.state_hash());
    for (std::size_t i = 0; i < s.size(); ++i) {
        EXPECT_GE(s.position[i].x, 0.0);
        EXPECT_LT(s.position[i].x, s.lx);
        EXPECT_GE(s.position[i].y, 0.5 - 1e-9);
        EXPECT_LE(s.position[i].y, s.ly - 0.5 + 1e-9);
    }
}

TEST(World, ObserversSeeEveryEventInTimeOrderAndCountersAgree) {
    auto d = periodic_gas(300, 0.05, 0.8, 9);
    d.bottom.kind = d.top.kind = vg::WallKind::Sawtooth;
    vg::World w(d);
    Recorder rec;
    w.add_observer(&rec);
    w.advance_to(100.0);
    const auto& c = w.counters();
    EXPECT_EQ(rec.collisions, c.collisions);
    EXPECT_EQ(rec.walls, c.wall_hits);
    EXPECT_TRUE(rec.ordered);
    EXPECT_NEAR(rec.energy_loss, c.energy_dissipated, 1e-9 * c.energy_dissipated);
    EXPECT_NEAR(rec.wall_energy, c.energy_injected, 1e-9 * c.energy_injected);
    // Energy bookkeeping: E(t) = E(0) + injected - dissipated.
    vg::World fresh(d);
    EXPECT_NEAR(w.kinetic_energy(), fresh.kinetic_energy() + c.energy_injected - c.energy_dissipated,
                1e-9 * c.energy_injected);
}

TEST(World, ValidationModeChecksTheWholeSystemAlongTheRun) {
    // engine.validate_every = K: the whole system is checked after every K-th event, and passes.
    auto d = periodic_gas(500, 0.4, 0.95, 4);
    d.initial.placement = vg::Placement::Lattice;
    d.engine.validate_every = 1000;
    vg::World w(d);
    EXPECT_NO_THROW(w.advance_collisions(50000));
    EXPECT_GT(w.counters().events, 50000u);
    EXPECT_EQ(w.counters().validations, w.counters().events / 1000);
    d.engine.validate_every = 0;  // off: no check at all
    vg::World unchecked(d);
    unchecked.advance_collisions(1000);
    EXPECT_EQ(unchecked.counters().validations, 0u);
}

TEST(World, GrazingContactAcrossThePeriodicSideIsResolvedNotRepeatedForever) {
    // Two disks in contact across the periodic x side, moving almost tangentially. The pair scan
    // rounds the separation as (x_a - lx) - x_b; the collision resolver used to round it as
    // (x_a - x_b) - lx. For these numbers (found by search) the two differ in the last bit, so the
    // scan saw the pair approaching and touching (collide now) while the resolver saw it receding
    // (no impulse): the same collision came back at the same instant until the clock-stop guard
    // fired. Found by a randomized-definition fuzz of the engine (rough disks, sinusoidal wall).
    // Now both round alike, so the disks get their impulse and part.
    vg::WorldDef d;
    d.species[0].count = 2;
    d.lx = d.ly = 10.0;
    d.bottom.kind = d.top.kind = vg::WallKind::Periodic;
    d.initial.placement = vg::Placement::Given;
    d.initial.given.position = {{9.571427732105892, 5.757804892113774}, {0.22390895443219838, 5.0}};
    d.initial.given.velocity = {{-0.7578048921137741, -0.6524812223263065}, {0.0, 0.0}};
    d.engine.validate_every = 1;
    vg::World w(d);
    Recorder rec;
    w.add_observer(&rec);
    EXPECT_NO_THROW(w.advance_events(2000));  // the guard fires after 1020 events at one time
    EXPECT_GE(rec.collisions, 1u);            // the grazing contact got its impulse
    EXPECT_GT(w.time(), 0.0);
}
