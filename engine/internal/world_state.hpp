#pragma once
// Internal state of a World. Plain vectors and values only, so the whole state (random stream
// included) can be copied, hashed and, later, serialised for bit-exact checkpoints.

#include <cstdint>
#include <vector>

#include "engine/counters.hpp"
#include "engine/event_observer.hpp"
#include "engine/internal/cell_grid.hpp"
#include "engine/internal/event_queue.hpp"
#include "engine/internal/huge_page_allocator.hpp"
#include "engine/kernels/collision_law.hpp"
#include "engine/kernels/free_flight.hpp"
#include "engine/kernels/sinusoidal_wall.hpp"
#include "engine/never.hpp"
#include "engine/rng.hpp"
#include "engine/snapshot.hpp"
#include "engine/world_def.hpp"

namespace vg {

// A particle in its delayed state: position r at its own time t; it moves freely until its next
// event. 64 bytes, so one cache line per particle, holding everything a neighbour's pair test
// reads (the spin, used only when two rough disks collide, lives in its own array).
struct Particle {
    Vec2 r;
    Vec2 v;
    double t = 0.0;
    // The time before which a pair found by a neighbour's scan is kept: this particle's next event
    // time, or +infinity when that event is a cell crossing (see dynamics.hpp). A copy of ev[i],
    // kept here so the pair test reads one cache line per neighbour, not two.
    double horizon = kNever;
    std::uint32_t species = 0;
    std::uint32_t cell = 0;
    std::uint32_t count = 0;  // bumped whenever v or w changes: invalidates partners' events
    std::uint32_t id = 0;     // the particle's public index (slots are re-sorted by cell)
};
static_assert(sizeof(Particle) == 64, "a particle record is one cache line");

enum class EventKind : std::uint8_t {
    None,
    Collision,
    WallBottom,
    WallTop,
    CellCross,
    Recheck,  // look again later (a sinusoidal wall beyond the search horizon)
};

// Directions of a cell crossing.
enum class Exit : std::uint8_t { MinusX, PlusX, MinusY, PlusY };

// The earliest pair collision a particle found in its last scan of its neighbourhood (kept even
// when a cell crossing comes first), so that the scan after a crossing need only look at the
// cells that just came into reach. Valid while the partner's collision counter is unchanged.
struct PairCandidate {
    double time = kNever;
    std::uint32_t partner = kNoPartner;
    std::uint32_t partner_count = 0;
    static constexpr std::uint32_t kNoPartner = 0xffffffffu;
};

// What a disk does next by itself: leave its cell, meet a wall, or look again later.
struct OwnEvent {
    double time = kNever;
    EventKind kind = EventKind::None;
    Exit exit = Exit::MinusX;
};

// A slot's next event, with the pair candidate of its last scan (32 bytes, one array: the event
// popped and the candidate a crossing keeps sit in the same cache line). For kind == Collision the
// partner is cand.partner, and time == cand.time.
struct Event {
    double time = kNever;
    EventKind kind = EventKind::None;
    Exit exit = Exit::MinusX;
    PairCandidate cand;
};
static_assert(sizeof(Event) == 32, "an event and its candidate share half a cache line");

struct PairTable {
    double sigma = 1.0;  // (sigma_i + sigma_j) / 2
    PairParams law;
};

struct WorldState {
    WorldDef def;  // resolved
    double lx = 0.0, ly = 0.0;
    bool periodic_y = false;
    bool rough = false;
    std::vector<SpeciesInfo> species;
    std::vector<double> radius_of;  // per species
    std::vector<PairTable> pairs;   // ns x ns
    std::size_t ns = 1;

    BigVector<Particle> p;
    BigVector<Event> ev;     // per slot
    BigVector<double> spin;  // per slot: angular velocity
    EventQueue queue;
    CellGrid grid;
    Rng wall_rng;
    Rng drive_rng;
    std::uint32_t drive_slot = 0;  // calendar slot of the driving kicks (= N), if driven
    double next_kick = 0.0;
    BigVector<double> last_collision;  // per slot: time of the disk's previous collision
    BigVector<std::uint32_t> streak;   // per slot: consecutive collisions within collapse_dt
    double now = 0.0;
    std::uint64_t next_sort_event = 0;      // counters.events at which slots are next sorted by cell
    std::uint64_t events_at_same_time = 0;  // consecutive events that did not advance the clock
    Counters counters;
    std::vector<EventObserver*> observers;

    double gravity = 0.0;
    SinusoidalWall sinusoidal[2];  // bottom, top (used when that wall is Sinusoidal)
    bool sinusoidal_walls = false;

    const PairTable& pair(std::uint32_t si, std::uint32_t sj) const { return pairs[si * ns + sj]; }
    // A particle's position and velocity at time t >= its own time (free flight, delayed state).
    Vec2 position_at(const Particle& a, double t) const {
        return flight_position(a.r, a.v, t - a.t, gravity);
    }
    Vec2 velocity_at(const Particle& a, double t) const { return flight_velocity(a.v, t - a.t, gravity); }
    const WallDef& wall(int side) const { return side == 0 ? def.bottom : def.top; }
    // Height of a wall's surface at time t (fixed walls at 0 and ly).
    double wall_y(int side, double t) const {
        if (wall(side).kind == WallKind::Sinusoidal) return sinusoidal[side].y(t);
        return side == 0 ? 0.0 : ly;
    }
};

// What follows from the definition alone (resolved def, tables, walls, the cell grid's geometry for
// n disks and empty cells): the first step of a new World and of a restored one (world.cpp).
void set_up_static(WorldState& s, const WorldDef& def, std::size_t n);

}  // namespace vg
