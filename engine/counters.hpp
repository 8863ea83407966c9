#pragma once
// Counters: the running totals a World keeps over its whole run (events, collisions, wall hits,
// energy exchanged with each source, wall impulses, virial), read through World::counters().

#include <cstdint>

namespace vg {

class ByteWriter;
class ByteReader;

struct Counters {
    std::uint64_t events = 0;        // events popped from the calendar, stale ones included
    std::uint64_t stale_events = 0;  // popped but invalidated (partner changed since prediction)
    std::uint64_t collisions = 0;    // resolved pair collisions
    std::uint64_t wall_hits = 0;
    std::uint64_t cell_crossings = 0;
    std::uint64_t kicks = 0;         // white-noise driving kicks
    std::uint64_t tc_elastic = 0;    // collisions made elastic by the TC model
    std::uint64_t validations = 0;   // whole-system checks passed (engine.validate_every)
    double energy_injected = 0.0;    // net energy given by the walls
    double energy_driven = 0.0;      // net energy given by homogeneous driving (kicks, drift removal)
    double energy_dissipated = 0.0;  // lost in pair collisions
    // Sum of |energy change| over wall hits and driving: the gross exchange with the energy sources.
    // A thermal wall both gives and takes, so with an elastic gas the net injection averages to zero
    // and only this sets the scale of an energy balance.
    double energy_exchanged = 0.0;
    double wall_impulse_y[2] = {0.0, 0.0};  // momentum given by bottom [0] and top [1] walls
    double virial =
        0.0;  // sum over collisions (each once) of r_ij . Delta p_i: P V = N T + virial / (2 t) in 2D
};

// The counters as bytes, for checkpoints (engine/state_bytes.hpp; engine/world_state_io.cpp): the
// world's own and the averaging stage's copies at its start (app/run/run_steps.cpp).
void put_counters(ByteWriter& out, const Counters& c);
Counters get_counters(ByteReader& in);

}  // namespace vg
