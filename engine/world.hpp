#pragma once
// World: the one context object that owns a simulation's state (particles, event calendar, cell
// list, random stream, counters). No globals: many Worlds may live side by side.
//
// Typical use:
//   vg::World world(def);          // throws std::invalid_argument when check(def) fails
//   world.add_observer(&stats);    // non-owning
//   world.advance_to(100.0);       // process every event with time <= 100
//   vg::Snapshot s = world.snapshot();

#include <cstdint>
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "engine/counters.hpp"
#include "engine/event_observer.hpp"
#include "engine/live_parameters.hpp"
#include "engine/snapshot.hpp"
#include "engine/state_bytes.hpp"
#include "engine/world_def.hpp"

namespace vg {

// Raised when the dynamics reaches an impossible state (an overlap, a particle outside the box):
// a bug or an inelastic collapse, never something a caller should continue from.
class EngineError : public std::runtime_error {
  public:
    using std::runtime_error::runtime_error;
};

// Thrown by the constructor when its `stop` callback answered true between two start-up stages
// (placement, cell grid, calendar): the caller asked to stop before the world was ready.
class Stopped : public std::runtime_error {
  public:
    using std::runtime_error::runtime_error;
};

struct WorldState;  // engine/internal/world_state.hpp

class World {
  public:
    explicit World(const WorldDef& def);
    // As above, asking `stop` now and then during start-up (every few thousand placement attempts
    // and between stages); throws Stopped when it answers true. The engine never waits on it.
    World(const WorldDef& def, const std::function<bool()>& stop);
    ~World();
    World(World&&) noexcept;
    World& operator=(World&&) noexcept;
    World(const World&);
    World& operator=(const World&);

    // The resolved definition (counts, matrices and box size filled in).
    const WorldDef& definition() const;
    double time() const;
    std::size_t size() const;
    double lx() const;
    double ly() const;

    // Processes every event with time <= t, then sets the clock to t (t >= time()).
    void advance_to(double t);
    // The same, but processing at most `max_events` events: returns true when the clock reached t,
    // false when the budget ran out first (the clock is then at the last event's time, short of t).
    // Repeated calls process exactly the events of one advance_to(t), so a caller can cut any
    // advance into pieces of bounded work, whatever the simulated time they span.
    bool advance_to(double t, std::uint64_t max_events);
    // Processes exactly n events (stale ones included); returns the number processed
    // (fewer only when no event is left, e.g. a single free particle in a periodic box).
    std::uint64_t advance_events(std::uint64_t n);
    // Processes events until `collisions` more pair collisions have been resolved.
    void advance_collisions(std::uint64_t collisions);

    Snapshot snapshot() const;
    void fill_snapshot(Snapshot& out) const;  // reuses out's storage

    const Counters& counters() const;
    double kinetic_energy() const;    // translational + rotational
    double potential_energy() const;  // m g y summed (0 without gravity)
    Vec2 momentum() const;

    // Full check: no pair overlaps beyond the tolerance, every centre inside the box and in its
    // cell. Throws EngineError naming time, particles and overlap.
    void validate() const;

    // FNV-1a hash of the complete dynamical state (positions, velocities, spins, times, clock).
    std::uint64_t state_hash() const;

    // The parameters that can change while the World runs (engine/live_parameters.hpp).
    LiveParameters live_parameters() const;
    // Applies them at the current time (an event boundary), re-predicts every event and validates
    // the whole system (engine/world_live.cpp). Throws std::invalid_argument naming the parameter
    // when check() refuses the result or a part that needs a new World (a periodic or sinusoidal
    // wall) would change; the World is then unchanged.
    void set_live_parameters(const LiveParameters& p);

    void add_observer(EventObserver* observer);
    void remove_observer(EventObserver* observer);

    // The complete state as bytes (engine/world_state_io.cpp): clock, particles in their slots, every
    // pending predicted event with its pair candidate, the calendar as it is (keys, buckets, width,
    // ring position), the cell lists, both random streams, the counters and the sort schedule.
    // Nothing is re-predicted on restore, so the restored World continues with the same computation
    // as this one, bit for bit (re-predicting at the checkpoint's time would round differently).
    // Observers are not part of it: the caller saves its own and adds them again.
    void save_state(ByteWriter& out) const;
    // A World in the state save_state wrote, for the definition `def` the saved World was built from
    // (the caller's to check, e.g. by a hash of its run file; a live parameter changed since
    // construction is not in the bytes). Throws std::invalid_argument if check(def) fails, StateError
    // for bytes that cannot be that state (truncated, out of range, another N or grid, inconsistent
    // lists) and EngineError if the restored state fails validate().
    static World restore(const WorldDef& def, ByteReader& in);

  private:
    explicit World(std::unique_ptr<WorldState> s);
    std::unique_ptr<WorldState> s_;
};

}  // namespace vg
