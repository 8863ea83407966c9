#include "engine/internal/dynamics.hpp"

#include <cmath>
#include <sstream>
#include <string>

#include "engine/assert.hpp"
#include "engine/internal/periodic_images.hpp"
#include "engine/kernels/pair_time.hpp"
#include "engine/kernels/wall_law.hpp"
#include "engine/never.hpp"
#include "engine/world.hpp"

namespace vg {
namespace {

inline void drift(const WorldState& s, Particle& a, double now) {
    a.r = s.position_at(a, now);
    a.v = s.velocity_at(a, now);
    a.t = now;
}

// Wall events on curved paths or with sinusoidal walls: fixed walls by the free-flight kernels,
// sinusoidal ones by the root search of sinusoidal_wall.hpp up to the particle's other events, or 16
// wall periods ahead (then a Recheck).
void wall_events(const WorldState& s, const Particle& a, double rad, OwnEvent& e) {
    const EventKind kinds[2] = {EventKind::WallBottom, EventKind::WallTop};
    const Exit exits[2] = {Exit::MinusY, Exit::PlusY};
    for (int side = 0; side < 2; ++side) {
        double t;
        if (s.wall(side).kind == WallKind::Sinusoidal) {
            const double horizon = s.now + 16.0 / s.sinusoidal[side].frequency;  // searched ahead at most
            const double limit = std::min(e.time, horizon);
            t = sinusoidal_wall_time(s.now, a.r.y, a.v.y, s.gravity, rad, s.sinusoidal[side],
                                     side == 0 ? 1.0 : -1.0, limit);
            if (t == kNever && e.time > horizon) e = {horizon, EventKind::Recheck, Exit::MinusX};
            if (t != kNever) t -= s.now;
        } else {
            t = side == 0 ? bottom_wall_time(a.r.y, a.v.y, rad, s.gravity)
                          : top_wall_time(a.r.y, a.v.y, s.ly - rad, s.gravity);
        }
        if (s.now + t < e.time) e = {s.now + t, kinds[side], exits[side]};
    }
}

// Time of reaching a level `distance` away at constant `velocity` (same sign), from now; rounding
// that puts the disk already past it gives now.
inline double straight_arrival(const WorldState& s, double distance, double velocity) {
    return s.now + std::max(0.0, distance / velocity);
}

// Exit through the left or right side of cell column cx (x motion is straight, gravity or not).
inline OwnEvent x_exit(const WorldState& s, const Particle& a, std::uint32_t cx) {
    const CellGrid& g = s.grid;
    if (a.v.x > 0.0)
        return {straight_arrival(s, g.x_hi(cx) - a.r.x, a.v.x), EventKind::CellCross, Exit::PlusX};
    if (a.v.x < 0.0)
        return {straight_arrival(s, g.x_lo(cx) - a.r.x, a.v.x), EventKind::CellCross, Exit::MinusX};
    return {};
}

// own_event without gravity and with fixed walls, the common case: straight flight, so at most one
// exit per axis, and a fixed wall can only be met from the row next to it (cells are at least a
// diameter high, so the contact height of a disk lies in that row).
inline OwnEvent own_event_straight(const WorldState& s, const Particle& a, std::uint32_t cx,
                                   std::uint32_t cy) {
    OwnEvent e = x_exit(s, a, cx);
    const CellGrid& g = s.grid;
    if (a.v.y > 0.0) {
        if (s.periodic_y || cy + 1 < g.ny()) {
            const double t = straight_arrival(s, g.y_hi(cy) - a.r.y, a.v.y);
            if (t < e.time) e = {t, EventKind::CellCross, Exit::PlusY};
        } else {
            const double t = straight_arrival(s, s.ly - s.radius_of[a.species] - a.r.y, a.v.y);
            if (t < e.time) e = {t, EventKind::WallTop, Exit::PlusY};
        }
    } else if (a.v.y < 0.0) {
        if (s.periodic_y || cy > 0) {
            const double t = straight_arrival(s, g.y_lo(cy) - a.r.y, a.v.y);
            if (t < e.time) e = {t, EventKind::CellCross, Exit::MinusY};
        } else {
            const double t = straight_arrival(s, s.radius_of[a.species] - a.r.y, a.v.y);
            if (t < e.time) e = {t, EventKind::WallBottom, Exit::MinusY};
        }
    }
    return e;
}

// own_event under gravity or with a sinusoidal wall.
[[gnu::noinline]] OwnEvent own_event_curved(const WorldState& s, const Particle& a, std::uint32_t cx,
                                            std::uint32_t cy) {
    OwnEvent e = x_exit(s, a, cx);
    const CellGrid& g = s.grid;
    // Vertical exits: first passage up to the top of the cell or down to its bottom (parabolic
    // under gravity); a row bounded by a wall has the wall event instead.
    const double grav = s.gravity;
    const double t_up =
        s.periodic_y || cy + 1 < g.ny() ? time_to_rise(g.y_hi(cy) - a.r.y, a.v.y, grav) : kNever;
    const double t_down = s.periodic_y || cy > 0 ? time_to_fall(a.r.y - g.y_lo(cy), a.v.y, grav) : kNever;
    if (s.now + t_up < e.time) e = {s.now + t_up, EventKind::CellCross, Exit::PlusY};
    if (s.now + t_down < e.time) e = {s.now + t_down, EventKind::CellCross, Exit::MinusY};
    if (!s.periodic_y) wall_events(s, a, s.radius_of[a.species], e);
    return e;
}

// Earliest cell exit (or wall hit for rows bounded by a wall) of a particle at the current time;
// (cx, cy) is its cell.
inline OwnEvent own_event(const WorldState& s, const Particle& a, std::uint32_t cx, std::uint32_t cy) {
    if (s.gravity == 0.0 && !s.sinusoidal_walls) return own_event_straight(s, a, cx, cy);
    return own_event_curved(s, a, cx, cy);
}

// The hot loop: pair tests against every disk of the given cells. Written out by hand (periodic
// images from the cell offsets, the self pair rejected by the approach test since dr = 0) because
// this is where an event-driven code spends most of its time. A pair is kept only if it precedes
// the partner's own next event, unless that event is a cell crossing: a crossing rescans only the
// cells that come into reach, so it would not find this pair again (see dynamics.hpp). The
// partner's horizon says both at once.
template <bool kMono, bool kGravity>
inline void scan_pairs(const WorldState& s, std::uint32_t i, const Particle& a, const std::uint32_t* cells,
                       const CellOffset* shift, int nc, PairCandidate& best) {
    const PairTable* row = &s.pairs[a.species * s.ns];
    const double sigma_mono = row[0].sigma;
    const double now = s.now, g = s.gravity;
    // Locals, not members: the stores to the result below must not force reloads of these.
    const Particle* p = s.p.data();
    const std::uint32_t* next = s.grid.next_data();
    const Vec2 va = a.v;
    double best_t = best.time;
    const std::uint32_t end = s.grid.end();
    std::uint32_t best_j = end;
    // The non-empty cells first, without a branch per cell: at half a disk per cell, whether a
    // cell is empty is a coin flip the branch predictor loses (the end of each list was a quarter
    // of all mispredictions).
    std::uint32_t first[9];
    int which[9];
    int m = 0;
    for (int c = 0; c < nc; ++c) {
        const std::uint32_t h = s.grid.head(cells[c]);
        first[m] = h;
        which[m] = c;
        m += h != end;
    }
    for (int k = 0; k < m; ++k) {
        const int c = which[k];
        const double ax = a.r.x - shift[c].x, ay = a.r.y - shift[c].y;
        for (std::uint32_t j = first[k]; j != end; j = next[j]) {
            const Particle& b = p[j];
            const double tb = now - b.t;
            Vec2 dr{ax - (b.r.x + b.v.x * tb), ay - (b.r.y + b.v.y * tb)};
            Vec2 dv = va - b.v;
            if constexpr (kGravity) {
                dr.y += 0.5 * g * tb * tb;
                dv.y += g * tb;
            }
            if (dot(dr, dv) >= 0.0) continue;  // receding (or j == i): the common, cheap exit
            const double dt = pair_collision_time(dr, dv, kMono ? sigma_mono : row[b.species].sigma);
            const double tc = now + dt;
            if (tc < best_t && tc < b.horizon && j != i) {
                best_t = tc;
                best_j = j;
            }
        }
    }
    if (best_j != end) best = {best_t, best_j, p[best_j].count};
}

// Branch once per scan, not per pair.
void scan(const WorldState& s, std::uint32_t i, const std::uint32_t* cells, const CellOffset* shift, int nc,
          PairCandidate& best) {
    const Particle& a = s.p[i];
    if (s.gravity > 0.0) {
        if (s.ns == 1)
            scan_pairs<true, true>(s, i, a, cells, shift, nc, best);
        else
            scan_pairs<false, true>(s, i, a, cells, shift, nc, best);
    } else {
        if (s.ns == 1)
            scan_pairs<true, false>(s, i, a, cells, shift, nc, best);
        else
            scan_pairs<false, false>(s, i, a, cells, shift, nc, best);
    }
}

// Stores i's next event, the earlier of its own (cell, wall) event and its pair candidate.
void schedule(WorldState& s, std::uint32_t i, const OwnEvent& own, const PairCandidate& best) {
    Event& e = s.ev[i];
    e.cand = best;
    if (best.time < own.time) {
        e.time = best.time;
        e.kind = EventKind::Collision;
        e.exit = Exit::MinusX;
    } else {
        e.time = own.time;
        e.kind = own.kind;
        e.exit = own.exit;
    }
    VG_ASSERT(e.time >= s.now, "an event is never predicted before the present");
    s.p[i].horizon = e.kind == EventKind::CellCross ? kNever : e.time;
    s.queue.update(i, e.time);
}

// Full prediction: own events and every pair of the 3x3 neighbourhood.
void predict(WorldState& s, std::uint32_t i) {
    Particle& a = s.p[i];
    drift(s, a, s.now);
    const std::uint32_t cx = s.grid.cx(a.cell), cy = s.grid.cy(a.cell);
    const OwnEvent own = own_event(s, a, cx, cy);
    std::uint32_t cells[9];
    CellOffset shift[9];
    const int nc = s.grid.neighbourhood(cx, cy, cells, shift);
    PairCandidate best;
    scan(s, i, cells, shift, nc, best);
    schedule(s, i, own, best);
}

// What can stop a collapse, measured on 1000 disks at eta = 0.1-0.6 (tests/engine/collapse_test.cpp):
// the TC model keeps alpha = 0.05-0.3 running, but not alpha = 0, whatever tc (1e-4 to 0.1): a
// perfectly inelastic pair leaves its collision with no normal relative velocity and meets again at
// once, elastic or not. Nothing is suggested that is already on.
std::string collapse_advice(double pair_alpha, double tc) {
    const std::string enable_tc = tc > 0.0 ? "" : " and enable the TC model (engine.tc > 0)";
    if (pair_alpha == 0.0)
        return "this pair has alpha = 0: perfectly inelastic disks stick and meet again at once, which the "
               "TC model does not prevent; raise alpha above 0" +
               enable_tc;
    if (tc > 0.0) return "lower the density or the inelasticity (the TC model is on)";
    return "lower the density or the inelasticity, or enable the TC model (engine.tc > 0)";
}

// Inelastic collapse (infinitely many collisions in a finite time) shows as a disk colliding
// again and again with almost no time in between; it never ends by itself, so stop with a message.
void check_collapse(WorldState& s, std::uint32_t i, std::uint32_t j) {
    const EngineOptions& o = s.def.engine;
    for (std::uint32_t k : {i, j}) {
        if (s.now - s.last_collision[k] < o.collapse_dt) {
            if (++s.streak[k] < o.collapse_streak) continue;
            std::ostringstream os;
            os.precision(10);
            const Particle& a = s.p[k];
            const Particle& partner = s.p[k == i ? j : i];
            os << "inelastic collapse at t = " << s.now << ": disk " << a.id << " near (" << a.r.x << ", "
               << a.r.y << ") collided " << s.streak[k] << " times within " << o.collapse_dt
               << " of each other (last partner " << partner.id << "); "
               << collapse_advice(s.pair(a.species, partner.species).law.alpha, o.tc);
            throw EngineError(os.str());
        }
        s.streak[k] = 0;
    }
}

void resolve_collision(WorldState& s, std::uint32_t i, std::uint32_t j) {
    VG_ASSERT(i != j && j < s.p.size(), "a collision has two distinct disks");
    Particle& a = s.p[i];
    Particle& b = s.p[j];
    drift(s, a, s.now);
    drift(s, b, s.now);
    const Vec2 dr = contact_separation(s, a.r, b.r);
    const double dist = norm(dr);
    const Vec2 n = (1.0 / dist) * dr;
    const PairTable& pt = s.pair(a.species, b.species);
    check_collapse(s, i, j);
    // A grazing pair predicted to meet can be found receding at contact by rounding; it gets no
    // impulse. Approach is tested exactly as the predictor tests it (the sign of dr . dv, with dr
    // rounded as in the scan: contact_separation).
    if (dot(dr, a.v - b.v) < 0.0) {
        double& wa = s.spin[i];
        double& wb = s.spin[j];
        const PairState pre{a.v, b.v, wa, wb};
        PairParams law = pt.law;
        const double tc = s.def.engine.tc;
        if (tc > 0.0 && (s.now - s.last_collision[i] < tc || s.now - s.last_collision[j] < tc)) {
            law.alpha = 1.0;  // TC model: a disk still "in contact" collides elastically
            ++s.counters.tc_elastic;
        }
        s.last_collision[i] = s.last_collision[j] = s.now;
        const CollisionOutcome out =
            s.rough ? collide_rough(pre, n, law) : collide_smooth(pre, n, law.m1, law.m2, law.alpha);
        a.v = out.post.v1;
        b.v = out.post.v2;
        wa = out.post.w1;
        wb = out.post.w2;
        ++a.count;
        ++b.count;
        ++s.counters.collisions;
        s.counters.energy_dissipated += out.energy_loss;
        s.counters.virial += dot(dr, out.impulse);
        if (!s.observers.empty()) {
            CollisionRecord rec;
            rec.time = s.now;
            rec.i = a.id;
            rec.j = b.id;
            rec.r_i = a.r;
            rec.r_j = a.r - dr;
            rec.v_i_pre = pre.v1;
            rec.v_j_pre = pre.v2;
            rec.v_i_post = a.v;
            rec.v_j_post = b.v;
            rec.w_i_pre = pre.w1;
            rec.w_j_pre = pre.w2;
            rec.w_i_post = wa;
            rec.w_j_post = wb;
            rec.impulse = out.impulse;
            rec.energy_loss = out.energy_loss;
            for (EventObserver* o : s.observers) o->on_collision(rec);
        }
    }
    // j's horizon is this collision: without the reset, i's scan would reject the pair (i, j)
    // against it. (i's own horizon is never read by i's scan.)
    b.horizon = kNever;
    predict(s, i);
    predict(s, j);
}

void resolve_wall(WorldState& s, std::uint32_t i, WallSide side) {
    Particle& a = s.p[i];
    drift(s, a, s.now);
    const SpeciesInfo& sp = s.species[a.species];
    const double rad = s.radius_of[a.species];
    const WallDef& wall = side == WallSide::Bottom ? s.def.bottom : s.def.top;
    const double direction = side == WallSide::Bottom ? 1.0 : -1.0;  // into the gas
    const int k = static_cast<int>(side);
    a.r.y = s.wall_y(k, s.now) + direction * rad;  // exactly at contact
    const Vec2 pre = a.v;
    switch (wall.kind) {
        case WallKind::Sinusoidal:
            a.v = sawtooth_wall(a.v, s.sinusoidal[k].v(s.now));
            break;  // elastic, wall frame
        case WallKind::Elastic:
            a.v = elastic_wall(a.v);
            break;
        case WallKind::Sawtooth:
            a.v = sawtooth_wall(a.v, direction * wall.velocity);
            break;
        case WallKind::Thermal:
            a.v = thermal_wall(a.v, direction, wall.temperature, sp.mass, wall.redraw_tangential, s.wall_rng);
            break;
        case WallKind::Periodic:
            break;  // unreachable: no wall events in a periodic box
    }
    ++a.count;
    ++s.counters.wall_hits;
    const double de = 0.5 * sp.mass * (norm2(a.v) - norm2(pre));
    const double dpy = sp.mass * (a.v.y - pre.y);
    s.counters.energy_injected += de;
    s.counters.energy_exchanged += std::abs(de);
    s.counters.wall_impulse_y[static_cast<int>(side)] += dpy;
    if (!s.observers.empty()) {
        const WallRecord rec{
            s.now, a.id, side, a.r, pre, a.v, de, dpy, sp.mass * (a.v.x - pre.x), s.wall_y(k, s.now)};
        for (EventObserver* o : s.observers) o->on_wall(rec);
    }
    predict(s, i);
}

void resolve_crossing(WorldState& s, std::uint32_t i, Exit exit) {
    Particle& a = s.p[i];
    drift(s, a, s.now);
    const CellGrid& g = s.grid;
    // The step from a table, not a switch: the four exits come in random order, and a four-way
    // branch on them mispredicts most of the time. Wrapping around a periodic side is rare.
    static constexpr int kDx[4] = {-1, 1, 0, 0}, kDy[4] = {0, 0, -1, 1};  // Exit's order
    const int dx = kDx[static_cast<int>(exit)], dy = kDy[static_cast<int>(exit)];
    std::uint32_t x = g.cx(a.cell) + static_cast<std::uint32_t>(dx),
                  y = g.cy(a.cell) + static_cast<std::uint32_t>(dy);
    if (x >= g.nx()) [[unlikely]] {  // stepped past either side (unsigned wrap below 0)
        const bool right = dx > 0;
        x = right ? 0 : g.nx() - 1;
        a.r.x += right ? -s.lx : s.lx;
    }
    if (y >= g.ny()) [[unlikely]] {
        const bool up = dy > 0;
        y = up ? 0 : g.ny() - 1;
        a.r.y += up ? -s.ly : s.ly;
    }
    s.grid.remove(i, a.cell);
    a.cell = g.index(x, y);
    s.grid.insert(i, a.cell);
    ++s.counters.cell_crossings;
    // The trajectory is unchanged, so the pairs of the cells still in reach were all tested at the
    // last scan, and the best of them is the stored candidate, as long as its partner has not
    // changed course since. Then only the cells coming into reach need testing.
    const PairCandidate kept = s.ev[i].cand;
    if (kept.partner != PairCandidate::kNoPartner && s.p[kept.partner].count != kept.partner_count) {
        predict(s, i);
        return;
    }
    std::uint32_t cells[3];
    CellOffset shift[3];
    const int nc = g.entering(x, y, dx, dy, cells, shift);
    PairCandidate best = kept;
    scan(s, i, cells, shift, nc, best);
    schedule(s, i, own_event(s, a, x, y), best);
}

// One white-noise kick: a Gaussian velocity change to one disk chosen uniformly, then the next
// kick after an exponential wait (Poisson kicks at rate N * kick_rate).
void resolve_kick(WorldState& s) {
    const DrivingDef& d = s.def.driving;
    const auto n = static_cast<std::uint32_t>(s.p.size());
    const std::uint32_t k = static_cast<std::uint32_t>(s.drive_rng.next_u64() % n);
    Particle& a = s.p[k];
    drift(s, a, s.now);
    const double m = s.species[a.species].mass;
    double variance = d.strength / d.kick_rate;
    if (d.convention == NoiseConvention::EqualForce) variance /= m * m;
    const double sd = std::sqrt(variance);
    const Vec2 pre = a.v;
    a.v += Vec2{sd * s.drive_rng.normal(), sd * s.drive_rng.normal()};
    ++a.count;
    ++s.counters.kicks;
    const double de = 0.5 * m * (norm2(a.v) - norm2(pre));
    s.counters.energy_driven += de;
    s.counters.energy_exchanged += std::abs(de);
    predict(s, k);
    if (d.remove_drift && s.periodic_y && s.counters.kicks % n == 0) remove_drift(s);
    s.next_kick = s.now - std::log(s.drive_rng.uniform_pos()) / (d.kick_rate * n);
    s.queue.update(s.drive_slot, s.next_kick);
}

// Events that no longer move the clock (a disk resting on a floor under gravity, bouncing at zero
// height; a grazing pair rounding both ways; a very inelastic cluster collapsing, where the
// collision times underflow to zero before the collapse guard's streak is reached) would repeat
// forever: stop with a message instead.
// The advice names what helps the event that stalled: a pair stuck colliding gets the collapse
// guard's advice (alpha = 0 is not helped by the TC model), and nothing is offered that is already on.
[[gnu::noinline, gnu::cold]] void clock_did_not_advance(WorldState& s, std::uint32_t slot) {
    if (++s.events_at_same_time < 1000 + 10 * static_cast<std::uint64_t>(s.p.size())) return;
    std::ostringstream os;
    os.precision(17);
    const Particle& a = s.p[slot];
    const Event& e = s.ev[slot];
    const double tc = s.def.engine.tc;
    os << "the clock stopped at t = " << s.now << ": " << s.events_at_same_time
       << " events in a row at that time, the last for disk " << a.id << " at (" << a.r.x << ", " << a.r.y
       << ")";
    if (e.kind == EventKind::Collision) {
        const Particle& b = s.p[e.cand.partner];
        os << " with disk " << b.id
           << "; an inelastic collapse (disks colliding again and again at one instant) "
           << "cannot be followed by hard-disk dynamics: "
           << collapse_advice(s.pair(a.species, b.species).law.alpha, tc);
    } else {
        os << "; a disk resting on a floor under gravity, or an inelastic collapse (disks colliding again "
              "and again at one instant, in the gas or at a wall), cannot be followed by hard-disk dynamics "
              "(give it a bounce velocity, use a vibrating floor, lower the inelasticity"
           << (tc > 0.0 ? "" : ", or enable the TC model with engine.tc > 0") << ")";
    }
    throw EngineError(os.str());
}

inline void check_clock_advances(WorldState& s, double t, std::uint32_t slot) {
    if (t > s.now)
        s.events_at_same_time = 0;
    else
        clock_did_not_advance(s, slot);
}

}  // namespace

void remove_drift(WorldState& s) {
    Vec2 p{};
    double mass = 0.0, e0 = 0.0, e1 = 0.0;
    for (const Particle& a : s.p) {
        const double m = s.species[a.species].mass;
        p += m * a.v;
        mass += m;
        e0 += 0.5 * m * norm2(a.v);
    }
    const Vec2 vcm = (1.0 / mass) * p;
    for (Particle& a : s.p) {
        drift(s, a, s.now);
        a.v -= vcm;
        ++a.count;
        e1 += 0.5 * s.species[a.species].mass * norm2(a.v);
    }
    s.counters.energy_driven += e1 - e0;
    s.counters.energy_exchanged += std::abs(e1 - e0);
    predict_all(s);
}

void predict_all(WorldState& s) {
    for (Particle& a : s.p) a.horizon = kNever;
    for (std::uint32_t i = 0; i < s.p.size(); ++i) predict(s, i);
}

void process_next_event(WorldState& s) {
    const std::uint32_t i = s.queue.top();
    if (i == s.drive_slot && s.def.driving.kind != Driving::None) {
        s.now = s.next_kick;
        ++s.counters.events;
        resolve_kick(s);
        return;
    }
    // At large N every event starts with cache misses on a random slot: fetch the likely next
    // one's records now, so they arrive while this event is handled.
    if (const std::uint32_t k = s.queue.runner_up(); k < s.p.size()) {
        __builtin_prefetch(&s.p[k]);
        __builtin_prefetch(&s.ev[k]);
    }
    const Event e = s.ev[i];
    VG_ASSERT(e.time == s.queue.time_of(i) && e.time >= s.now,
              "the calendar's key is the slot's event, and the clock never runs backwards");
    check_clock_advances(s, e.time, i);
    s.now = e.time;
    ++s.counters.events;
    switch (e.kind) {
        case EventKind::Collision:
            if (s.p[e.cand.partner].count != e.cand.partner_count) {
                ++s.counters.stale_events;
                predict(s, i);
            } else {
                resolve_collision(s, i, e.cand.partner);
            }
            break;
        case EventKind::WallBottom:
            resolve_wall(s, i, WallSide::Bottom);
            break;
        case EventKind::WallTop:
            resolve_wall(s, i, WallSide::Top);
            break;
        case EventKind::CellCross:
            resolve_crossing(s, i, e.exit);
            break;
        case EventKind::Recheck:
            predict(s, i);
            break;
        case EventKind::None:
            break;
    }
    // By now the likely next slot's record has arrived: fetch the cell-list heads its scan reads.
    if (const std::uint32_t k = s.queue.runner_up(); k < s.p.size()) s.grid.prefetch_heads(s.p[k].cell);
}

}  // namespace vg
