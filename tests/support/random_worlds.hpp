#pragma once
// Random world definitions for robustness and completeness tests: drawn from vg::Rng (bit-exact
// on every platform, unlike <random>'s distributions), sensible and extreme values mixed, and with
// impossible values mixed in on request.

#include <cmath>
#include <cstdint>

#include "engine/rng.hpp"
#include "engine/world_def.hpp"

namespace vg::testing {

struct RandomRange {
    int max_species = 3;
    int max_count = 300;            // disks per species
    double min_alpha = 0.3;         // normal restitution drawn from [min_alpha, 1]
    bool impossible_values = true;  // now and then a value check() must refuse
    bool gravity = true;
    bool driving = true;
};

struct Draw {
    Rng rng;
    bool wild = true;  // impossible values allowed
    double uniform(double a, double b) { return a + (b - a) * rng.uniform(); }
    double log_uniform(double a, double b) { return std::exp(uniform(std::log(a), std::log(b))); }
    int integer(int a, int b) {
        return a + static_cast<int>(rng.next_u64() % static_cast<std::uint64_t>(b - a + 1));
    }
    bool one_in(int k) { return integer(1, k) == 1; }
    // Now and then (1 in k) an impossible value, if allowed.
    bool bad(int k) { return wild && one_in(k); }
};

inline WallDef random_wall(Draw& d, WallKind kind) {
    WallDef w;
    w.kind = kind;
    w.velocity = d.bad(60) ? d.uniform(-1, 0.1) : d.log_uniform(0.01, 10);
    w.temperature = d.bad(60) ? d.uniform(-1, 0.1) : d.log_uniform(0.01, 10);
    w.redraw_tangential = d.one_in(2);
    w.amplitude = d.bad(60) ? d.uniform(-1, 0.1) : d.log_uniform(0.01, 3);
    w.frequency = d.bad(60) ? d.uniform(-1, 0.1) : d.log_uniform(0.01, 10);
    w.phase = d.uniform(-10, 10);
    return w;
}

inline WorldDef random_definition(std::uint64_t seed, const RandomRange& range = {}) {
    Draw d{Rng(seed), range.impossible_values};
    WorldDef w;
    w.species.clear();
    const int ns = d.integer(1, range.max_species);
    for (int s = 0; s < ns; ++s) {
        SpeciesDef sp;
        sp.mass = d.bad(60) ? d.uniform(-1, 0.01) : d.log_uniform(0.05, 20);
        sp.diameter = d.bad(60) ? d.uniform(-1, 0.01) : d.log_uniform(0.1, 5);
        sp.count = d.one_in(20) ? 0 : static_cast<std::size_t>(d.integer(1, range.max_count));
        if (sp.count == 0) sp.fraction = d.uniform(0, 1);
        w.species.push_back(sp);
    }
    w.n_total = static_cast<std::size_t>(d.integer(1, range.max_count));
    w.alpha_all = d.bad(60) ? d.uniform(-0.5, 1.5) : d.uniform(range.min_alpha, 1.0);
    w.alpha_t_all = d.one_in(3) ? -1.0 : d.uniform(-1.0, 1.0);
    if (d.one_in(4)) {
        w.lx = d.uniform(0.5, 60);
        w.ly = d.uniform(0.5, 60);
    }
    w.eta0 = d.bad(30) ? d.uniform(0.5, 1.0) : d.log_uniform(0.001, 0.5);
    w.aspect = d.one_in(5) ? d.log_uniform(0.01, 100) : 1.0;
    const WallKind kinds[] = {WallKind::Periodic, WallKind::Elastic, WallKind::Sawtooth, WallKind::Thermal,
                              WallKind::Sinusoidal};
    const WallKind bottom = kinds[d.integer(0, 4)];
    const WallKind top = bottom == WallKind::Periodic ? bottom : kinds[d.integer(1, 4)];
    w.bottom = random_wall(d, bottom);
    w.top = random_wall(d, top);
    w.gravity = range.gravity && d.one_in(4) ? d.log_uniform(0.001, 10) : 0.0;
    w.initial.temperature = d.log_uniform(0.01, 10);
    w.initial.placement = d.one_in(4) ? Placement::Lattice : Placement::Random;
    w.initial.velocities = d.one_in(5) ? VelocityStart::FixedSpeed : VelocityStart::Gaussian;
    if (range.driving && d.one_in(4)) {
        w.driving.kind = Driving::WhiteNoise;
        w.driving.strength = d.log_uniform(0.001, 10);
        w.driving.kick_rate = d.log_uniform(0.01, 100);
        w.driving.convention =
            d.one_in(2) ? NoiseConvention::EqualForce : NoiseConvention::EqualVelocityKicks;
    }
    w.engine.validate_every = 50;
    if (d.one_in(6)) w.engine.cell_occupancy = d.log_uniform(0.01, 20);
    if (d.one_in(6)) w.engine.tc = d.log_uniform(1e-6, 1e-2);
    w.seed = seed;
    return w;
}

}  // namespace vg::testing
