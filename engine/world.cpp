#include "engine/world.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

#include "engine/internal/dynamics.hpp"
#include "engine/internal/initial_state.hpp"
#include "engine/internal/slot_order.hpp"
#include "engine/internal/validation.hpp"
#include "engine/never.hpp"

namespace vg {
namespace {

// One event plus the periodic chores that keep the run fast and checked.
inline void run_event(WorldState& s, std::uint64_t validate_every) {
    process_next_event(s);
    if (validate_every && s.counters.events % validate_every == 0) {
        validate_state(s);
        ++s.counters.validations;
    }
    if (s.counters.events >= s.next_sort_event) sort_slots_by_cell(s);
}

// Random streams, one per consumer (see derive_seed).
// The numbers are part of every seed's trajectory: never renumber them.
enum class Stream : std::uint64_t { Initial = 1, Walls = 2, Driving = 3 };
std::uint64_t stream_seed(std::uint64_t seed, Stream stream) {
    return derive_seed(seed, static_cast<std::uint64_t>(stream));
}

void build_tables(WorldState& s) {
    const WorldDef& d = s.def;
    s.ns = d.species.size();
    s.species.clear();
    s.radius_of.clear();
    for (const auto& sp : d.species) {
        s.species.push_back(
            {sp.name, sp.mass, sp.diameter, sp.inertia_factor * sp.mass * sp.diameter * sp.diameter / 4.0});
        s.radius_of.push_back(0.5 * sp.diameter);
    }
    s.pairs.assign(s.ns * s.ns, {});
    s.rough = false;
    for (std::size_t a = 0; a < s.ns; ++a)
        for (std::size_t b = 0; b < s.ns; ++b) {
            PairTable& t = s.pairs[a * s.ns + b];
            t.sigma = 0.5 * (s.species[a].diameter + s.species[b].diameter);
            t.law = {s.species[a].mass,     s.species[b].mass,      s.species[a].diameter,
                     s.species[b].diameter, s.species[a].inertia,   s.species[b].inertia,
                     d.alpha[a * s.ns + b], d.alpha_t[a * s.ns + b]};
            s.rough = s.rough || t.law.alpha_t != -1.0;
        }
}

void hash_bytes(std::uint64_t& h, const void* data, std::size_t n) {
    const auto* p = static_cast<const unsigned char*>(data);
    for (std::size_t k = 0; k < n; ++k) {
        h ^= p[k];
        h *= 0x100000001b3ULL;
    }
}

}  // namespace

// What follows from the definition alone: the resolved def, the tables, the walls, the cell grid's
// geometry for n disks. Shared by a new World and a restored one (world_state_io.cpp).
void set_up_static(WorldState& s, const WorldDef& def, std::size_t n) {
    if (auto err = check(def)) throw std::invalid_argument(err->parameter + ": " + err->message);
    s.def = resolve(def);
    s.lx = s.def.lx;
    s.ly = s.def.ly;
    s.periodic_y = is_periodic_y(s.def);
    s.gravity = s.def.gravity;
    build_tables(s);
    double max_d = 0.0;
    for (const auto& sp : s.species) max_d = std::max(max_d, sp.diameter);
    const double density = static_cast<double>(n) / (s.lx * s.ly);
    for (int side = 0; side < 2; ++side) {
        const WallDef& w = side == 0 ? s.def.bottom : s.def.top;
        s.sinusoidal[side] = {side == 0 ? 0.0 : s.ly, w.amplitude, w.frequency, w.phase};
        s.sinusoidal_walls = s.sinusoidal_walls || w.kind == WallKind::Sinusoidal;
    }
    // A sinusoidal wall dips below its rest position: the cells cover its whole reach.
    s.grid.build(s.lx, -wall_reach(s.def.bottom), s.ly + wall_reach(s.def.top), s.periodic_y, max_d,
                 std::sqrt(s.def.engine.cell_occupancy / density), n);
}

World::World(const WorldDef& def) : World(def, [] { return false; }) {}

World::World(const WorldDef& def, const std::function<bool()>& stop) : s_(std::make_unique<WorldState>()) {
    auto check_stop = [&stop] {
        if (stop()) throw Stopped("stopped while the world was being set up");
    };
    if (auto err = check(def)) throw std::invalid_argument(err->parameter + ": " + err->message);
    WorldState& s = *s_;
    const WorldDef resolved = resolve(def);
    Rng init_rng(stream_seed(resolved.seed, Stream::Initial));
    s.wall_rng = Rng(stream_seed(resolved.seed, Stream::Walls));
    s.drive_rng = Rng(stream_seed(resolved.seed, Stream::Driving));
    InitialState init = make_initial_state(resolved, init_rng, stop);
    check_stop();
    const std::size_t n = init.position.size();
    set_up_static(s, def, n);
    check_stop();

    s.p.resize(n);
    s.ev.assign(n, Event{});
    for (std::uint32_t i = 0; i < n; ++i) {
        Particle& a = s.p[i];
        a.r = init.position[i];
        a.v = init.velocity[i];
        a.species = init.species[i];
        a.id = i;
        a.cell = s.grid.cell_at(a.r);
        s.grid.insert(i, a.cell);
    }
    s.spin.assign(init.omega.begin(), init.omega.end());
    init = InitialState{};  // release the start's arrays before the calendar and sort allocate theirs
    s.last_collision.assign(n, -kNever);
    s.streak.assign(n, 0);
    // One extra calendar slot, after the particles, holds the next driving kick.
    s.drive_slot = static_cast<std::uint32_t>(n);
    s.queue.reset(n + 1);
    // Prefetching the next event's slot pays once the per-slot arrays (about 225 bytes a disk) are
    // far larger than L2; measured: +6-13% at 10^5 and 10^6 disks, -3% at 10^4 (bench, eta 0.05-0.3).
    constexpr std::size_t kPrefetchFrom = 50000;
    s.queue.track_runner_up(n >= kPrefetchFrom);
    check_stop();
    predict_all(s);
    check_stop();
    if (s.def.driving.kind != Driving::None) {
        s.next_kick =
            -std::log(s.drive_rng.uniform_pos()) / (s.def.driving.kick_rate * static_cast<double>(n));
        s.queue.update(s.drive_slot, s.next_kick);
    }
    s.queue.tune(s.now);
    sort_slots_by_cell(s);
}

World::~World() = default;
World::World(World&&) noexcept = default;
World& World::operator=(World&&) noexcept = default;
World::World(const World& o) : s_(std::make_unique<WorldState>(*o.s_)) {
    s_->observers.clear();
}
World& World::operator=(const World& o) {
    if (this != &o) {
        s_ = std::make_unique<WorldState>(*o.s_);
        s_->observers.clear();
    }
    return *this;
}

const WorldDef& World::definition() const {
    return s_->def;
}
double World::time() const {
    return s_->now;
}
std::size_t World::size() const {
    return s_->p.size();
}
double World::lx() const {
    return s_->lx;
}
double World::ly() const {
    return s_->ly;
}
const Counters& World::counters() const {
    return s_->counters;
}

void World::advance_to(double t) {
    advance_to(t, std::numeric_limits<std::uint64_t>::max());
}

bool World::advance_to(double t, std::uint64_t max_events) {
    WorldState& s = *s_;
    if (!(t >= s.now)) throw std::invalid_argument("advance_to: target time is before the current time");
    const std::uint64_t every = s.def.engine.validate_every;
    for (std::uint64_t done = 0; s.queue.top_time() <= t; ++done) {
        if (done == max_events) return false;
        run_event(s, every);
    }
    s.now = t;
    return true;
}

std::uint64_t World::advance_events(std::uint64_t n) {
    WorldState& s = *s_;
    const std::uint64_t every = s.def.engine.validate_every;
    std::uint64_t done = 0;
    for (; done < n && s.queue.top_time() < kNever; ++done) run_event(s, every);
    return done;
}

void World::advance_collisions(std::uint64_t collisions) {
    WorldState& s = *s_;
    const std::uint64_t target = s.counters.collisions + collisions;
    const std::uint64_t every = s.def.engine.validate_every;
    while (s.counters.collisions < target && s.queue.top_time() < kNever) run_event(s, every);
}

Snapshot World::snapshot() const {
    Snapshot out;
    fill_snapshot(out);
    return out;
}

void World::fill_snapshot(Snapshot& out) const {
    const WorldState& s = *s_;
    out.time = s.now;
    out.lx = s.lx;
    out.ly = s.ly;
    out.bottom = s.def.bottom.kind;
    out.top = s.def.top.kind;
    out.wall_y[0] = s.periodic_y ? 0.0 : s.wall_y(0, s.now);
    out.wall_y[1] = s.periodic_y ? s.ly : s.wall_y(1, s.now);
    out.wall_reach[0] = vg::wall_reach(s.def.bottom);
    out.wall_reach[1] = vg::wall_reach(s.def.top);
    out.species = s.species;
    out.counters = s.counters;
    const std::size_t n = s.p.size();
    out.position.resize(n);
    out.velocity.resize(n);
    out.omega.resize(n);
    out.species_of.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
        const Particle& a = s.p[i];
        Vec2 r = s.position_at(a, s.now);
        if (r.x < 0.0)
            r.x += s.lx;
        else if (r.x >= s.lx)
            r.x -= s.lx;
        if (s.periodic_y) {
            if (r.y < 0.0)
                r.y += s.ly;
            else if (r.y >= s.ly)
                r.y -= s.ly;
        }
        out.position[a.id] = r;
        out.velocity[a.id] = s.velocity_at(a, s.now);
        out.omega[a.id] = s.spin[i];
        out.species_of[a.id] = a.species;
    }
}

double World::kinetic_energy() const {
    double e = 0.0;
    for (std::size_t i = 0; i < s_->p.size(); ++i) {
        const Particle& a = s_->p[i];
        const double w = s_->spin[i];
        const SpeciesInfo& sp = s_->species[a.species];
        e += 0.5 * (sp.mass * norm2(s_->velocity_at(a, s_->now)) + sp.inertia * w * w);
    }
    return e;
}

double World::potential_energy() const {
    double e = 0.0;
    for (const Particle& a : s_->p)
        e += s_->species[a.species].mass * s_->gravity * s_->position_at(a, s_->now).y;
    return e;
}

Vec2 World::momentum() const {
    Vec2 p{};
    for (const Particle& a : s_->p) p += s_->species[a.species].mass * s_->velocity_at(a, s_->now);
    return p;
}

void World::validate() const {
    validate_state(*s_);
}

std::uint64_t World::state_hash() const {
    std::uint64_t h = 0xcbf29ce484222325ULL;
    hash_bytes(h, &s_->now, sizeof(double));
    // In public index order, so the hash does not depend on how slots are currently sorted.
    std::vector<std::uint32_t> slot_of(s_->p.size());
    for (std::uint32_t k = 0; k < s_->p.size(); ++k) slot_of[s_->p[k].id] = k;
    for (std::uint32_t k : slot_of) {
        const Particle& a = s_->p[k];
        const double v[6] = {a.r.x, a.r.y, a.v.x, a.v.y, s_->spin[k], a.t};
        hash_bytes(h, v, sizeof v);
    }
    return h;
}

void World::add_observer(EventObserver* observer) {
    if (observer && std::find(s_->observers.begin(), s_->observers.end(), observer) == s_->observers.end())
        s_->observers.push_back(observer);
}

void World::remove_observer(EventObserver* observer) {
    auto& o = s_->observers;
    o.erase(std::remove(o.begin(), o.end(), observer), o.end());
}

}  // namespace vg
