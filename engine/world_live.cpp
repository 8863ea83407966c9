// World::set_live_parameters: parameter changes in place (see engine/live_parameters.hpp).
#include <cmath>
#include <stdexcept>

#include "engine/internal/dynamics.hpp"
#include "engine/internal/validation.hpp"
#include "engine/live_parameters.hpp"
#include "engine/world.hpp"

namespace vg {
namespace {

bool same_fixed_wall_part(const WallDef& a, const WallDef& b) {
    // A sinusoidal wall's reach sizes the cell grid, and a periodic y is a different topology.
    auto fixed_kind = [](WallKind k) { return k == WallKind::Periodic || k == WallKind::Sinusoidal; };
    if (fixed_kind(a.kind) || fixed_kind(b.kind)) {
        return a.kind == b.kind && a.amplitude == b.amplitude && a.frequency == b.frequency &&
               a.phase == b.phase;
    }
    return true;
}

}  // namespace

LiveParameters live_parameters(const WorldDef& d) {
    return {d.alpha, d.alpha_t, d.bottom, d.top, d.gravity, d.driving};
}

WorldDef with_live_parameters(WorldDef d, const LiveParameters& p) {
    d.alpha = p.alpha;
    d.alpha_t = p.alpha_t;
    d.bottom = p.bottom;
    d.top = p.top;
    d.gravity = p.gravity;
    d.driving = p.driving;
    return d;
}

LiveParameters World::live_parameters() const {
    return vg::live_parameters(s_->def);
}

void World::set_live_parameters(const LiveParameters& p) {
    WorldState& s = *s_;
    const std::size_t nn = s.ns * s.ns;
    if (p.alpha.size() != nn || p.alpha_t.size() != nn) {
        throw std::invalid_argument("alpha: the restitution matrices must be " + std::to_string(s.ns) +
                                    " x " + std::to_string(s.ns) + " (one entry per species pair)");
    }
    if (!same_fixed_wall_part(s.def.bottom, p.bottom) || !same_fixed_wall_part(s.def.top, p.top)) {
        throw std::invalid_argument(
            "walls: a periodic or sinusoidal wall (and its amplitude, frequency, phase) fixes the cell grid; "
            "changing it needs a new world (restart)");
    }
    const WorldDef next = with_live_parameters(s.def, p);
    if (auto err = check(next)) throw std::invalid_argument(err->parameter + ": " + err->message);

    // Every disk to now under the gravity it has flown with so far.
    for (Particle& a : s.p) {
        a.r = s.position_at(a, s.now);
        a.v = s.velocity_at(a, s.now);
        a.t = s.now;
        ++a.count;  // every stored prediction is void
    }
    const bool was_driven = s.def.driving.kind != Driving::None;
    const DrivingDef old_driving = s.def.driving;
    s.def = next;
    s.gravity = next.gravity;
    for (std::size_t k = 0; k < nn; ++k) {
        PairTable& t = s.pairs[k];
        t.law.alpha = next.alpha[k];
        t.law.alpha_t = next.alpha_t[k];
    }
    s.rough = false;
    for (const PairTable& t : s.pairs) s.rough = s.rough || t.law.alpha_t != -1.0;
    // The calendar's last popped minimum may lie ahead of now (advance_to stops between events), and
    // the new predictions may fall before it: restart its year at now, then size it for the new keys.
    // The event order is (time, slot) whatever the bucket width, so this changes no trajectory.
    s.queue.tune(s.now);
    predict_all(s);
    s.queue.tune(s.now);
    // Kicks come at Poisson times, which have no memory: a new rate (or driving switched on) draws
    // the next kick afresh from now; an unchanged rate keeps the one already drawn.
    const bool driven = next.driving.kind != Driving::None;
    const auto n = static_cast<double>(s.p.size());
    if (driven && (!was_driven || old_driving.kick_rate != next.driving.kick_rate)) {
        s.next_kick = s.now - std::log(s.drive_rng.uniform_pos()) / (next.driving.kick_rate * n);
    }
    s.queue.update(s.drive_slot, driven ? s.next_kick : kNever);
    validate_state(s);
    ++s.counters.validations;
}

}  // namespace vg
