#pragma once
// Definitions and measurements shared by the engine's physics tests.

#include <cstdint>

#include "engine/observables/eos.hpp"
#include "engine/world.hpp"

namespace vg::testing {

// N disks of unit mass and diameter at packing fraction eta in a fully periodic box.
inline WorldDef periodic_gas(std::size_t n, double eta, double alpha, std::uint64_t seed) {
    WorldDef d;
    d.species[0].count = n;
    d.eta0 = eta;
    d.alpha_all = alpha;
    d.seed = seed;
    d.bottom.kind = d.top.kind = WallKind::Periodic;
    if (eta > 0.35) d.initial.placement = Placement::Lattice;  // random insertion slows near jamming
    return d;
}

// Henderson's contact value for hard disks, chi = (1 - 7 eta / 16) / (1 - eta)^2 (paper ref. [31]),
// itself unit-tested in tests/observables/eos_test.cpp.
using obs::henderson_chi;

// Energy dissipated in collisions over energy injected at the walls, over `window` collisions
// after a transient of `transient` collisions. 1 in a steady state.
inline double dissipated_over_injected(World& w, std::uint64_t transient, std::uint64_t window) {
    w.advance_collisions(transient);
    const Counters c0 = w.counters();
    w.advance_collisions(window);
    const Counters& c1 = w.counters();
    return (c1.energy_dissipated - c0.energy_dissipated) / (c1.energy_injected - c0.energy_injected);
}

}  // namespace vg::testing
