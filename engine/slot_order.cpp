#include "engine/slot_order.hpp"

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

    std::vector<Particle> p(n);
    std::vector<Event> ev(n);
    std::vector<double> keys(s.queue.size());
    keys[n] = s.queue.time_of(s.drive_slot);  // the driving slot stays after the particles
    std::vector<double> last(n);
    std::vector<std::uint32_t> streak(n);
    for (std::size_t i = 0; i < n; ++i) {
        const std::uint32_t k = new_of[i];
        p[k] = s.p[i];
        ev[k] = s.ev[i];
        if (ev[k].kind == EventKind::Collision) ev[k].partner = new_of[ev[k].partner];
        keys[k] = s.queue.time_of(static_cast<std::uint32_t>(i));
        last[k] = s.last_collision[i];
        streak[k] = s.streak[i];
    }
    s.last_collision.swap(last);
    s.streak.swap(streak);
    s.p.swap(p);
    s.ev.swap(ev);
    s.queue.assign(keys);
    s.grid.clear();
    // Insert from the back so each cell's list runs in increasing slot order.
    for (std::size_t k = n; k-- > 0;) s.grid.insert(static_cast<std::uint32_t>(k), s.p[k].cell);
    // A disk crosses a few cells every ~10 events it takes part in: re-sort after ~20 events each.
    s.next_sort_event = s.counters.events + 20 * std::max<std::size_t>(n, 64);
}

}  // namespace vg
