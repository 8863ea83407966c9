// Profile accumulator on synthetic snapshots and records with known answers.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "engine/observables/profiles.hpp"

using namespace vg;
using namespace vg::obs;

namespace {

ProfileConfig one_species_config(int bins, double lx, double ly, double mass = 1.0, double sigma = 1.0) {
    ProfileConfig c;
    c.bins = bins;
    c.lx = lx;
    c.ly = ly;
    c.species = {SpeciesInfo{"1", mass, sigma, 0.5 * mass * sigma * sigma / 4.0}};
    c.alpha = {0.9};
    c.regions = {{"mid_cell", 0.4, 0.6}};
    return c;
}

Snapshot empty_snapshot(const ProfileConfig& c) {
    Snapshot s;
    s.lx = c.lx;
    s.ly = c.ly;
    s.species = c.species;
    return s;
}

void add_particle(Snapshot& s, Vec2 r, Vec2 v, double w = 0.0, std::uint32_t sp = 0) {
    s.position.push_back(r);
    s.velocity.push_back(v);
    s.omega.push_back(w);
    s.species_of.push_back(sp);
}

}  // namespace

TEST(Profiles, UniformGasGivesFlatDensityAndTemperature) {
    // 20 x 40 particles on a lattice, velocities (+-0.6, +-0.8), spin +-2: every slice holds the same
    // number of particles with Tx = m 0.36, Ty = m 0.64, Tr = I 4 exactly.
    const auto cfg = one_species_config(10, 20.0, 40.0, 2.0);
    ProfileAccumulator acc(cfg);
    acc.start(0.0);
    for (int t = 0; t < 3; ++t) {
        Snapshot s = empty_snapshot(cfg);
        for (int i = 0; i < 20; ++i)
            for (int j = 0; j < 40; ++j)
                add_particle(s, {i + 0.5, j + 0.5}, {(i + j + t) % 2 ? 0.6 : -0.6, (i + t) % 2 ? 0.8 : -0.8},
                             j % 2 ? 2.0 : -2.0);
        acc.sample(s);
        acc.end_block(t + 1.0);
    }
    const Profiles p = acc.profiles(3.0);
    ASSERT_EQ(p.y.size(), 10u);
    const double inertia = cfg.species[0].inertia;
    for (std::size_t b = 0; b < 10; ++b) {
        EXPECT_DOUBLE_EQ(p.at("rho").value[b], 1.0);
        EXPECT_NEAR(p.at("Tx").value[b], 2.0 * 0.36, 1e-12);
        EXPECT_NEAR(p.at("Ty").value[b], 2.0 * 0.64, 1e-12);
        EXPECT_NEAR(p.at("T").value[b], 2.0 * 0.5, 1e-12);
        EXPECT_NEAR(p.at("Tr").value[b], inertia * 4.0, 1e-12);
        EXPECT_NEAR(p.at("A").value[b], (2.0 * 0.64 - 2.0 * 0.36) / (2.0 * 1.0), 1e-12);
        EXPECT_NEAR(p.at("eta").value[b], std::numbers::pi / 4.0, 1e-12);
        EXPECT_NEAR(p.at("eta_over_eta0").value[b], 1.0, 1e-12);
        EXPECT_NEAR(p.at("P_yy_ideal").value[b], 2.0 * 0.64, 1e-12);
        EXPECT_NEAR(p.at("P_yy_kinetic").value[b], 2.0 * 0.64, 1e-12);
        // Identical blocks: zero error bars.
        EXPECT_NEAR(p.at("rho").error[b], 0.0, 1e-12);
    }
    const auto regions = acc.regions(3.0);
    ASSERT_EQ(regions.size(), 1u);
    EXPECT_NEAR(regions[0].at("rho").value, 1.0, 1e-12);
    EXPECT_NEAR(regions[0].at("T").value, 1.0, 1e-12);
}

TEST(Profiles, CollisionalStressIsSpreadOverTheSegmentBetweenCentres) {
    // One collision, centres at y = 2.5 and 4.5 (four slices of height 1 between them... half of
    // slice 2, all of slice 3, half of slice 4), impulse (0, 1) on the upper particle.
    const auto cfg = one_species_config(10, 5.0, 10.0);
    ProfileAccumulator acc(cfg);
    acc.start(0.0);
    CollisionRecord c;
    c.r_i = {1.0, 4.5};
    c.r_j = {1.0, 2.5};
    c.impulse = {0.0, 1.0};
    acc.on_collision(c);
    const Profiles p = acc.profiles(2.0);  // tau = 2
    const auto& coll = p.at("P_yy_collisional").value;
    // dp_y * dy = 2 spread over length 2: per slice (fraction f) 2 f / (lx * 1 * tau).
    EXPECT_NEAR(coll[2], 2.0 * 0.25 / (5.0 * 2.0), 1e-14);
    EXPECT_NEAR(coll[3], 2.0 * 0.5 / (5.0 * 2.0), 1e-14);
    EXPECT_NEAR(coll[4], 2.0 * 0.25 / (5.0 * 2.0), 1e-14);
    EXPECT_EQ(coll[1], 0.0);
    EXPECT_EQ(coll[5], 0.0);
    // The same collision with the labels swapped (impulse -1 on the lower one) gives the same stress.
    ProfileAccumulator acc2(cfg);
    std::swap(c.r_i, c.r_j);
    c.impulse = {0.0, -1.0};
    acc2.on_collision(c);
    EXPECT_NEAR(acc2.profiles(2.0).at("P_yy_collisional").value[3], coll[3], 1e-15);
}

TEST(Profiles, BouncingParticleGivesFlatMeasuredPressureEqualToWallForce) {
    // One disk (sigma = 1) bouncing between elastic walls at y = 0 and 10 with |v_y| = 1: momentum
    // balance says P_yy(y) = m v^2 / (lx (ly - sigma)) at every height, wall layers included, and
    // equal to the force per length on each wall.
    const double lx = 2.0, ly = 10.0, v = 1.0;
    const auto cfg = one_species_config(10, lx, ly);
    ProfileAccumulator acc(cfg);
    acc.start(0.0);
    const double period = 2.0 * (ly - 1.0) / v;
    const double dt = 0.01;
    const int periods = 20;
    const int steps = static_cast<int>(std::lround(periods * period / dt));
    double next_bounce_bottom = 0.0;  // leaves the bottom wall at t = 0
    double next_bounce_top = period / 2.0;
    for (int k = 0; k < steps; ++k) {
        const double t = (k + 0.5) * dt;
        while (next_bounce_top < t) {
            WallRecord w;
            w.side = WallSide::Top;
            w.r = {0.3, ly - 0.5};
            w.wall_y = ly;
            w.impulse_y = -2.0 * v;
            acc.on_wall(w);
            next_bounce_top += period;
        }
        while (next_bounce_bottom < t) {
            WallRecord w;
            w.side = WallSide::Bottom;
            w.r = {0.3, 0.5};
            w.impulse_y = 2.0 * v;
            acc.on_wall(w);
            next_bounce_bottom += period;
        }
        const double phase = std::fmod(t, period);
        const double y = phase < period / 2 ? 0.5 + v * phase : ly - 0.5 - v * (phase - period / 2);
        Snapshot s = empty_snapshot(cfg);
        add_particle(s, {0.3, y}, {0.0, phase < period / 2 ? v : -v});
        acc.sample(s);
    }
    const double tau = steps * dt;
    const Profiles p = acc.profiles(tau);
    const double expected = v * v / (lx * (ly - 1.0));
    for (std::size_t b = 0; b < 10; ++b) {
        EXPECT_NEAR(p.at("P_yy_measured").value[b] / expected, 1.0, 2e-3) << "slice " << b;
    }
    EXPECT_NEAR(acc.wall_pressure(0, tau).value / expected, 1.0, 1e-12);
    EXPECT_NEAR(acc.wall_pressure(1, tau).value / expected, 1.0, 1e-12);
}

// A run whose samples all fell into its first block closed the last block empty afterwards: it was
// counted among the blocks, and the error bars came out NaN from it.
TEST(Profiles, AnEmptyBlockOfNoTimeIsNotCounted) {
    const auto cfg = one_species_config(2, 4.0, 4.0);
    ProfileAccumulator acc(cfg);
    acc.start(0.0);
    Snapshot s = empty_snapshot(cfg);
    add_particle(s, {1.0, 1.0}, {1.0, 0.0}, 0.0);
    for (int k = 1; k <= 2; ++k) {
        acc.sample(s);
        acc.end_block(k);
    }
    acc.end_block(2.0);  // nothing since the last close
    EXPECT_EQ(acc.profiles(2.0).blocks, 2);
}

TEST(Profiles, TwoSpeciesGiveTemperatureRatios) {
    ProfileConfig cfg = one_species_config(4, 4.0, 4.0);
    cfg.species.push_back(SpeciesInfo{"light", 0.5, 1.0, 0.5 * 0.5 / 4.0});
    cfg.alpha = {0.9, 0.8, 0.8, 0.7};
    ProfileAccumulator acc(cfg);
    Snapshot s = empty_snapshot(cfg);
    for (int j = 0; j < 4; ++j) {
        add_particle(s, {0.5, j + 0.5}, {1.0, 2.0}, 1.0, 0);
        add_particle(s, {2.5, j + 0.5}, {1.0, 1.0}, 3.0, 1);
    }
    acc.sample(s);
    const Profiles p = acc.profiles(1.0);
    // T_1 = (1 + 4)/2, T_2 = 0.5 (1 + 1)/2; Tx ratio 0.5, Ty ratio 0.5/4, Tr ratio 0.5 * 9 / 1.
    EXPECT_NEAR(p.at("gamma").value[1], 0.5 / 2.5, 1e-14);
    EXPECT_NEAR(p.at("gamma_x").value[1], 0.5, 1e-14);
    EXPECT_NEAR(p.at("gamma_y").value[1], 0.125, 1e-14);
    EXPECT_NEAR(p.at("gamma_r").value[1], 4.5, 1e-14);
    EXPECT_NE(p.find("P_eq11"), nullptr);
    EXPECT_NEAR(p.at("rho_light").value[0], 0.25, 1e-14);
}

// With walls nothing wraps: a sinusoidal bottom wall below y = 0 pushes a disk through the lines
// between the wall and the centre, and only those inside the profile get the part crossing them.
// (Wrapping it, as for periodic y, put the wall's stress into the top slice, next to the other wall.)
TEST(Profiles, WallSegmentBelowTheProfileIsCutNotWrapped) {
    const auto cfg = one_species_config(10, 5.0, 10.0);
    ProfileAccumulator acc(cfg);
    WallRecord w;
    w.side = WallSide::Bottom;
    w.wall_y = -0.5;
    w.r = {1.0, 0.7};
    w.impulse_y = 3.0;
    acc.on_wall(w);
    const Profiles p = acc.profiles(1.0);
    const auto& coll = p.at("P_yy_collisional").value;
    // dp_y (r - r_wall)_y f_b / (lx dy tau) with f_0 = 0.7 / 1.2 of the segment in slice 0.
    EXPECT_NEAR(coll[0], 3.0 * 1.2 * (0.7 / 1.2) / 5.0, 1e-12);
    for (int b = 1; b < 10; ++b) EXPECT_EQ(coll[static_cast<std::size_t>(b)], 0.0) << "slice " << b;
}

TEST(Profiles, PeriodicImageSegmentWrapsAcrossTheBoundary) {
    // y periodic: r_j is the nearest image of its partner, here below y = 0. The segment from
    // -0.7 to 0.3 lies 0.7 in the top slice [9, 10) and 0.3 in the bottom slice [0, 1).
    auto cfg = one_species_config(10, 5.0, 10.0);
    cfg.periodic_y = true;
    ProfileAccumulator acc(cfg);
    CollisionRecord c;
    c.r_i = {1.0, 0.3};
    c.r_j = {1.0, -0.7};
    c.impulse = {0.0, 2.0};
    acc.on_collision(c);
    const Profiles p = acc.profiles(1.0);
    const auto& coll = p.at("P_yy_collisional").value;
    EXPECT_NEAR(coll[9], 2.0 * 1.0 * 0.7 / 5.0, 1e-12);
    EXPECT_NEAR(coll[0], 2.0 * 1.0 * 0.3 / 5.0, 1e-12);
    EXPECT_EQ(coll[1], 0.0);
}
