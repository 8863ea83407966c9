#pragma once
// The future-event calendar: exactly one entry per particle, keyed by the time of that
// particle's next predicted event.
//
// Design note. Event-driven MD spends most of its time here and in prediction, so the calendar is
// an indexed binary min-heap over particle slots: update(i, t) moves slot i to its new place
// (O(log N)), top() is O(1), and there is never more than one entry per particle, so memory is
// fixed and stale entries cannot pile up. Stale *events* (a partner changed after prediction)
// are detected by collision counters when popped, not searched for. Nodes carry their key next
// to the particle index so sifting touches one array. Ties are broken by particle index, which
// makes the order of simultaneous events (e.g. in a lattice start) deterministic.
//
// Contract: reset(n) gives n slots at +infinity; update(i, t) sets slot i's key; top() is the slot
// with the smallest key.

#include <cstdint>
#include <limits>
#include <vector>

namespace vg {

class EventQueue {
public:
    void reset(std::size_t n);
    void update(std::uint32_t id, double time);
    std::uint32_t top() const { return heap_[0].id; }
    double top_time() const { return heap_[0].time; }
    double time_of(std::uint32_t id) const { return heap_[pos_[id]].time; }
    std::size_t size() const { return heap_.size(); }
    bool valid() const;  // heap property and index consistency (tests, validation mode)

private:
    struct Node {
        double time;
        std::uint32_t id;
    };
    static bool before(const Node& a, const Node& b) {
        return a.time < b.time || (a.time == b.time && a.id < b.id);
    }
    void sift_up(std::size_t k);
    void sift_down(std::size_t k);

    std::vector<Node> heap_;
    std::vector<std::uint32_t> pos_;  // slot -> heap position
};

}  // namespace vg
