#include "engine/internal/slot_order.hpp"

#include <algorithm>

namespace vg {

void sort_slots_by_cell(WorldState& s) {
    const std::size_t n = s.p.size();
    const std::size_t ncells = static_cast<std::size_t>(s.grid.nx()) * s.grid.ny();
    std::vector<std::uint32_t> start(ncells + 1, 0);
    for (const Particle& a : s.p) ++start[a.cell + 1];
    for (std::size_t c = 0; c < ncells; ++c) start[c + 1] += start[c];
    std::vector<std::uint32_t> new_of(n);
    for (std::size_t i = 0; i < n; ++i) new_of[i] = start[s.p[i].cell]++;

    // Partners name old slots: renumber them first, then move every per-slot record along the
    // permutation's cycles in place (no second copy of the particles: peak memory stays low).
    for (Event& e : s.ev)
        if (e.cand.partner != PairCandidate::kNoPartner) e.cand.partner = new_of[e.cand.partner];
    constexpr std::uint32_t kDone = 0x80000000u;  // N < 2^31 (checked by the definition)
    for (std::uint32_t i = 0; i < n; ++i) {
        if (new_of[i] & kDone) continue;
        Particle p = s.p[i];
        Event e = s.ev[i];
        double last = s.last_collision[i];
        double spin = s.spin[i];
        std::uint32_t streak = s.streak[i];
        std::uint32_t j = new_of[i];
        new_of[i] |= kDone;
        while (j != i) {
            std::swap(p, s.p[j]);
            std::swap(e, s.ev[j]);
            std::swap(last, s.last_collision[j]);
            std::swap(spin, s.spin[j]);
            std::swap(streak, s.streak[j]);
            const std::uint32_t next = new_of[j] & ~kDone;
            new_of[j] |= kDone;
            j = next;
        }
        s.p[i] = p;
        s.ev[i] = e;
        s.last_collision[i] = last;
        s.spin[i] = spin;
        s.streak[i] = streak;
    }
    // A particle slot's calendar key is its event's time (validate_state checks it); slot n, if
    // any, is the driving kick, which does not move.
    std::vector<double> keys(s.queue.size());
    for (std::uint32_t k = 0; k < keys.size(); ++k) keys[k] = k < n ? s.ev[k].time : s.queue.time_of(k);
    s.queue.assign(keys);
    s.grid.clear();
    // Insert from the back so each cell's list runs in increasing slot order.
    for (std::size_t k = n; k-- > 0;) s.grid.insert(static_cast<std::uint32_t>(k), s.p[k].cell);
    // A disk crosses a few cells every ~10 events it takes part in: re-sort after ~20 events each.
    s.next_sort_event = s.counters.events + 20 * std::max<std::size_t>(n, 64);
}

}  // namespace vg
