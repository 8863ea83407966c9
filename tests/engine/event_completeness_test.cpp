// Completeness of the event calendar: the next velocity-changing event the engine resolves is the
// earliest contact (pair or wall) a brute-force test of all N(N-1)/2 pairs finds from the same
// state. This is the property the cell list, the one-event-per-particle calendar with lazy
// invalidation and the partial rescans after cell crossings must keep (dynamics.hpp): a missed
// contact lets disks pass through each other, a spurious one makes them bounce off nothing.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "engine/kernels/free_flight.hpp"
#include "engine/kernels/pair_time.hpp"
#include "engine/world.hpp"
#include "test_worlds.hpp"

namespace {

struct FirstContact : vg::EventObserver {
    bool seen = false;
    double time = 0.0;
    void on_collision(const vg::CollisionRecord& r) override { note(r.time); }
    void on_wall(const vg::WallRecord& r) override { note(r.time); }
    void note(double t) {
        if (!seen) time = t;
        seen = true;
    }
};

double wrap(double d, double l) {
    if (d > 0.5 * l) return d - l;
    if (d < -0.5 * l) return d + l;
    return d;
}

// Earliest future contact from a snapshot, by testing every pair (minimum image) and every disk
// against the walls at y = 0 and y = ly.
double brute_force_next_contact(const vg::Snapshot& s, double gravity) {
    const bool periodic_y = s.bottom == vg::WallKind::Periodic;
    double best = vg::kNever;
    const std::size_t n = s.size();
    for (std::size_t i = 0; i < n; ++i) {
        const double ri = 0.5 * s.species[s.species_of[i]].diameter;
        for (std::size_t j = i + 1; j < n; ++j) {
            const double rj = 0.5 * s.species[s.species_of[j]].diameter;
            vg::Vec2 dr = s.position[i] - s.position[j];
            dr.x = wrap(dr.x, s.lx);
            if (periodic_y) dr.y = wrap(dr.y, s.ly);
            best = std::min(best, vg::pair_collision_time(dr, s.velocity[i] - s.velocity[j], ri + rj));
        }
        if (!periodic_y) {
            const vg::Vec2 r = s.position[i], v = s.velocity[i];
            best = std::min(best, vg::time_to_fall(r.y - ri, v.y, gravity));
            best = std::min(best, vg::time_to_rise(s.ly - ri - r.y, v.y, gravity));
        }
    }
    return s.time + best;
}

// Steps the World event by event; before each contact, compares it with the brute-force forecast.
void expect_every_contact_on_time(vg::WorldDef d, int contacts, const std::string& label) {
    vg::World w(d);
    w.advance_collisions(2000);  // leave the start behind
    FirstContact seen;
    w.add_observer(&seen);
    for (int k = 0; k < contacts; ++k) {
        const vg::Snapshot s = w.snapshot();
        const double forecast = brute_force_next_contact(s, d.gravity);
        ASSERT_TRUE(std::isfinite(forecast)) << label;
        seen.seen = false;
        while (!seen.seen) ASSERT_EQ(w.advance_events(1), 1u) << label;
        const double tol = 1e-9 * std::max(1.0, std::abs(forecast));
        ASSERT_NEAR(seen.time, forecast, tol) << label << ": contact " << k << " at t = " << s.time;
    }
    EXPECT_NO_THROW(w.validate()) << label;
}

vg::WorldDef paper_box(std::size_t n, double eta0, double alpha, std::uint64_t seed) {
    vg::WorldDef d;
    d.species[0].count = n;
    d.eta0 = eta0;
    d.alpha_all = alpha;
    d.seed = seed;
    return d;  // sawtooth walls, v0 = 1
}

}  // namespace

TEST(EventCompleteness, DiluteElasticPeriodicGas) {
    expect_every_contact_on_time(vg::test::periodic_gas(150, 0.05, 1.0, 3), 4000, "periodic eta 0.05");
}

TEST(EventCompleteness, DensePeriodicGasOnASmallGrid) {
    // 3 x 3 cells: the neighbourhood wraps onto itself, each column holds several images.
    auto d = vg::test::periodic_gas(16, 0.35, 1.0, 5);
    d.engine.cell_occupancy = 2.0;
    expect_every_contact_on_time(d, 4000, "small periodic grid");
}

TEST(EventCompleteness, InelasticGasBetweenSawtoothWalls) {
    expect_every_contact_on_time(paper_box(150, 0.04, 0.9, 7), 4000, "vibrated alpha 0.9");
}

TEST(EventCompleteness, RoughBidisperseMixtureBetweenSawtoothWalls) {
    auto d = paper_box(0, 0.08, 0.8, 9);
    d.species = {vg::SpeciesDef{}, vg::SpeciesDef{}};
    d.species[0].count = 80;
    d.species[1].count = 40;
    d.species[1].diameter = 2.0;
    d.species[1].mass = 4.0;
    d.alpha_t_all = 0.4;
    expect_every_contact_on_time(d, 4000, "rough mixture");
}

TEST(EventCompleteness, GasUnderGravityOnAVibratingFloor) {
    auto d = paper_box(120, 0.05, 0.95, 11);
    d.gravity = 0.05;
    d.top.kind = vg::WallKind::Elastic;
    expect_every_contact_on_time(d, 4000, "gravity");
}

TEST(EventCompleteness, LargeCellsWithManyDisksEach) {
    auto d = vg::test::periodic_gas(150, 0.1, 0.9, 13);
    d.engine.cell_occupancy = 3.0;
    expect_every_contact_on_time(d, 4000, "occupancy 3");
}
