// Robustness over the whole space of definitions (issue: "never a crash, a hang or a NaN run").
// Random definitions, sensible and extreme mixed, with a few impossible values: each is refused by
// check() with a parameter name, or refused by the World with std::invalid_argument (a start that
// cannot be placed), or it builds and runs with the full validation every few events. A run may
// end only with the documented EngineError of an inelastic collapse (the dynamics of very
// inelastic, dense or gravity-bound gases); an overlap, a disk outside its cell, a non-finite value
// or any other exception is a bug. A longer campaign of this kind (about 10^4 definitions under
// ASan/UBSan) found the periodic-side rounding loop that world_test.cpp now pins.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>

#include "engine/rng.hpp"
#include "engine/world.hpp"

namespace {

struct Draw {
    vg::Rng rng;
    double uniform(double a, double b) { return a + (b - a) * rng.uniform(); }
    double log_uniform(double a, double b) { return std::exp(uniform(std::log(a), std::log(b))); }
    int integer(int a, int b) { return a + static_cast<int>(rng.next_u64() % static_cast<std::uint64_t>(b - a + 1)); }
    bool one_in(int k) { return integer(1, k) == 1; }
};

vg::WallDef random_wall(Draw& d, vg::WallKind kind) {
    vg::WallDef w;
    w.kind = kind;
    w.velocity = d.one_in(60) ? d.uniform(-1, 0.1) : d.log_uniform(0.01, 10);
    w.temperature = d.one_in(60) ? d.uniform(-1, 0.1) : d.log_uniform(0.01, 10);
    w.redraw_tangential = d.one_in(2);
    w.amplitude = d.one_in(60) ? d.uniform(-1, 0.1) : d.log_uniform(0.01, 3);
    w.frequency = d.one_in(60) ? d.uniform(-1, 0.1) : d.log_uniform(0.01, 10);
    w.phase = d.uniform(-10, 10);
    return w;
}

vg::WorldDef random_definition(std::uint64_t seed) {
    Draw d{vg::Rng(seed)};
    vg::WorldDef w;
    w.species.clear();
    const int ns = d.integer(1, 3);
    for (int s = 0; s < ns; ++s) {
        vg::SpeciesDef sp;
        sp.mass = d.one_in(60) ? d.uniform(-1, 0.01) : d.log_uniform(0.05, 20);
        sp.diameter = d.one_in(60) ? d.uniform(-1, 0.01) : d.log_uniform(0.1, 5);
        sp.count = d.one_in(20) ? 0 : static_cast<std::size_t>(d.integer(1, 300));
        if (sp.count == 0) sp.fraction = d.uniform(0, 1);
        w.species.push_back(sp);
    }
    w.n_total = static_cast<std::size_t>(d.integer(0, 300));
    w.alpha_all = d.one_in(60) ? d.uniform(-0.5, 1.5) : d.uniform(0.3, 1.0);
    w.alpha_t_all = d.one_in(3) ? -1.0 : d.uniform(-1.0, 1.0);
    if (d.one_in(4)) {
        w.lx = d.uniform(0.5, 60);
        w.ly = d.uniform(0.5, 60);
    }
    w.eta0 = d.one_in(30) ? d.uniform(0.5, 1.0) : d.log_uniform(0.001, 0.5);
    w.aspect = d.one_in(5) ? d.log_uniform(0.01, 100) : 1.0;
    const vg::WallKind kinds[] = {vg::WallKind::Periodic, vg::WallKind::Elastic, vg::WallKind::Sawtooth,
                                  vg::WallKind::Thermal, vg::WallKind::Sinusoidal};
    const vg::WallKind bottom = kinds[d.integer(0, 4)];
    const vg::WallKind top = bottom == vg::WallKind::Periodic ? bottom : kinds[d.integer(1, 4)];
    w.bottom = random_wall(d, bottom);
    w.top = random_wall(d, top);
    w.gravity = d.one_in(4) ? d.log_uniform(0.001, 10) : 0.0;
    w.initial.temperature = d.log_uniform(0.01, 10);
    w.initial.placement = d.one_in(4) ? vg::Placement::Lattice : vg::Placement::Random;
    w.initial.velocities = d.one_in(5) ? vg::VelocityStart::FixedSpeed : vg::VelocityStart::Gaussian;
    if (d.one_in(4)) {
        w.driving.kind = vg::Driving::WhiteNoise;
        w.driving.strength = d.log_uniform(0.001, 10);
        w.driving.kick_rate = d.log_uniform(0.01, 100);
        w.driving.convention = d.one_in(2) ? vg::NoiseConvention::EqualForce : vg::NoiseConvention::EqualVelocityKicks;
    }
    w.engine.validate_every = 50;
    if (d.one_in(6)) w.engine.cell_occupancy = d.log_uniform(0.01, 20);
    if (d.one_in(6)) w.engine.tc = d.log_uniform(1e-6, 1e-2);
    w.seed = seed;
    return w;
}

}  // namespace

TEST(RandomDefinitions, AreRefusedByNameOrRunValidatedUntilTheEndOrAnInelasticCollapse) {
    int refused = 0, ran = 0, collapsed = 0;
    for (std::uint64_t c = 0; c < 300; ++c) {
        const vg::WorldDef def = random_definition(1000 + c);
        if (const auto err = vg::check(def)) {
            EXPECT_FALSE(err->parameter.empty()) << "case " << c << ": " << err->message;
            EXPECT_FALSE(err->message.empty()) << "case " << c;
            ++refused;
            continue;
        }
        try {
            vg::World w(def);
            w.advance_events(4000);
            EXPECT_TRUE(std::isfinite(w.kinetic_energy())) << "case " << c;
            w.validate();
            ++ran;
        } catch (const std::invalid_argument& e) {
            EXPECT_NE(std::string(e.what()).find("eta0"), std::string::npos) << "case " << c << ": " << e.what();
            ++refused;
        } catch (const vg::EngineError& e) {
            const std::string what = e.what();
            EXPECT_NE(what.find("inelastic collapse"), std::string::npos) << "case " << c << ": " << what;
            EXPECT_EQ(what.find("validation failed"), std::string::npos) << "case " << c << ": " << what;
            ++collapsed;
        }
    }
    std::printf("random definitions: %d refused, %d ran, %d ended in an inelastic collapse\n", refused, ran,
                collapsed);
    EXPECT_GT(ran, 100);  // the draw must exercise the engine, not only the checks
}
