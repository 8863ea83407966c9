// World::save_state and World::restore: the World's complete state as bytes (see world.hpp).
//
// Design note. The definition (and what follows from it: tables, walls, the grid's geometry) is
// rebuilt from the WorldDef; only what the run changes is written, field by field: the clock, every
// slot's particle, event and candidate, the per-slot arrays, the calendar's internals, the cell
// lists, the random streams, the counters and the chores' schedule. Restoring checks every index
// and count before use, then runs the full validation, so a restored World is either the saved one
// or an error.
#include <cmath>
#include <vector>

#include "engine/internal/validation.hpp"
#include "engine/internal/world_state.hpp"
#include "engine/world.hpp"

namespace vg {
namespace {

constexpr std::uint32_t kStateVersion = 1;

void put_rng(ByteWriter& out, const Rng& r) {
    for (std::uint64_t w : r.state()) out.put(w);
}
Rng get_rng(ByteReader& in, const char* what) {
    Rng::State st{};
    for (auto& w : st) w = in.get<std::uint64_t>(what);
    if (st == Rng::State{}) throw StateError(std::string(what) + ": an all-zero random state");
    Rng r;
    r.set_state(st);
    return r;
}

}  // namespace

void put_counters(ByteWriter& out, const Counters& c) {
    for (std::uint64_t v : {c.events, c.stale_events, c.collisions, c.wall_hits, c.cell_crossings, c.kicks,
                            c.tc_elastic, c.validations})
        out.put(v);
    for (double v : {c.energy_injected, c.energy_driven, c.energy_dissipated, c.energy_exchanged,
                     c.wall_impulse_y[0], c.wall_impulse_y[1], c.virial})
        out.put(v);
}
Counters get_counters(ByteReader& in) {
    Counters c;
    for (std::uint64_t* v : {&c.events, &c.stale_events, &c.collisions, &c.wall_hits, &c.cell_crossings,
                             &c.kicks, &c.tc_elastic, &c.validations})
        *v = in.get<std::uint64_t>("counters");
    for (double* v : {&c.energy_injected, &c.energy_driven, &c.energy_dissipated, &c.energy_exchanged,
                      &c.wall_impulse_y[0], &c.wall_impulse_y[1], &c.virial})
        *v = in.get<double>("counters");
    return c;
}

void World::save_state(ByteWriter& out) const {
    const WorldState& s = *s_;
    const std::size_t n = s.p.size();
    out.reserve(n * (64 + 40 + 8 + 8 + 4 + 20 + 8) + 4096);
    out.tag("WRLD");
    out.put(kStateVersion);
    out.put<std::uint64_t>(n);
    out.put<std::uint64_t>(s.ns);
    out.put(s.grid.nx());
    out.put(s.grid.ny());
    out.put(s.now);
    out.put(s.next_sort_event);
    out.put(s.events_at_same_time);
    out.put(s.drive_slot);
    out.put(s.next_kick);
    put_rng(out, s.wall_rng);
    put_rng(out, s.drive_rng);
    put_counters(out, s.counters);
    out.tag("PART");
    for (const Particle& a : s.p) {
        for (double v : {a.r.x, a.r.y, a.v.x, a.v.y, a.t, a.horizon}) out.put(v);
        for (std::uint32_t v : {a.species, a.cell, a.count, a.id}) out.put(v);
    }
    out.tag("EVNT");
    for (const Event& e : s.ev) {
        out.put(e.time);
        out.put(e.kind);
        out.put(e.exit);
        out.put(e.cand.time);
        out.put(e.cand.partner);
        out.put(e.cand.partner_count);
    }
    out.tag("SLOT");
    out.put_values(s.spin);
    out.put_values(s.last_collision);
    out.put_values(s.streak);
    s.queue.save(out);
    out.tag("CELL");
    s.grid.save_lists(out);
    out.tag("END.");
}

World::World(std::unique_ptr<WorldState> s) : s_(std::move(s)) {}

World World::restore(const WorldDef& def, ByteReader& in) {
    in.expect_tag("WRLD");
    if (const auto v = in.get<std::uint32_t>("world state version"); v != kStateVersion)
        throw StateError("world state version " + std::to_string(v) + ", this build reads " +
                         std::to_string(kStateVersion));
    const std::uint64_t n = in.get<std::uint64_t>("number of disks");
    // Every disk takes well over 100 bytes below: a count beyond the data is refused before the
    // grid allocates anything for it.
    if (n > in.left() / 100) throw StateError("number of disks: more than the data holds");
    auto ws = std::make_unique<WorldState>();
    WorldState& s = *ws;
    if (auto err = check(def)) throw std::invalid_argument(err->parameter + ": " + err->message);
    if (resolve(def).n_total != n)
        throw StateError("number of disks: " + std::to_string(n) + " saved, the definition has " +
                         std::to_string(resolve(def).n_total));
    set_up_static(s, def, n);
    if (in.get<std::uint64_t>("number of species") != s.ns) throw StateError("number of species differs");
    const auto nx = in.get<std::uint32_t>("cell grid"), ny = in.get<std::uint32_t>("cell grid");
    if (nx != s.grid.nx() || ny != s.grid.ny()) throw StateError("cell grid: another size");
    const std::uint32_t cells = nx * ny;
    s.now = in.get<double>("clock");
    s.next_sort_event = in.get<std::uint64_t>("sort schedule");
    s.events_at_same_time = in.get<std::uint64_t>("events at one time");
    s.drive_slot = in.get<std::uint32_t>("driving slot");
    s.next_kick = in.get<double>("next kick");
    if (!std::isfinite(s.now) || s.drive_slot != n) throw StateError("clock or driving slot out of range");
    s.wall_rng = get_rng(in, "wall random stream");
    s.drive_rng = get_rng(in, "driving random stream");
    s.counters = get_counters(in);

    in.expect_tag("PART");
    s.p.resize(n);
    std::vector<char> id_seen(n, 0);
    for (Particle& a : s.p) {
        for (double* v : {&a.r.x, &a.r.y, &a.v.x, &a.v.y, &a.t, &a.horizon}) *v = in.get<double>("particle");
        for (std::uint32_t* v : {&a.species, &a.cell, &a.count, &a.id})
            *v = in.get<std::uint32_t>("particle");
        if (a.species >= s.ns || a.cell >= cells || a.id >= n || id_seen[a.id])
            throw StateError("particle: species, cell or index out of range");
        id_seen[a.id] = 1;
    }
    in.expect_tag("EVNT");
    s.ev.resize(n);
    for (Event& e : s.ev) {
        e.time = in.get<double>("event");
        e.kind = in.get_enum<EventKind>("event kind", 6);
        e.exit = in.get_enum<Exit>("event exit", 4);
        e.cand.time = in.get<double>("pair candidate");
        e.cand.partner = in.get<std::uint32_t>("pair candidate");
        e.cand.partner_count = in.get<std::uint32_t>("pair candidate");
        if (e.cand.partner != PairCandidate::kNoPartner && e.cand.partner >= n)
            throw StateError("pair candidate: partner out of range");
        if (e.kind == EventKind::Collision && e.cand.partner == PairCandidate::kNoPartner)
            throw StateError("event: a collision without a partner");
    }
    in.expect_tag("SLOT");
    in.get_values(s.spin, "spins", n);
    in.get_values(s.last_collision, "collision times", n);
    in.get_values(s.streak, "collision streaks", n);
    s.queue.reset(n + 1);
    s.queue.load(in);
    in.expect_tag("CELL");
    s.grid.load_lists(in);
    for (std::uint32_t i = 0; i < n; ++i)
        if (!s.grid.contains(s.p[i].cell, i)) throw StateError("cell list: a disk is not in its cell's list");
    in.expect_tag("END.");
    validate_state(s);
    return World(std::move(ws));
}

}  // namespace vg
