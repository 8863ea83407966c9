#pragma once
// The future-event calendar: exactly one entry per particle, keyed by the time of that
// particle's next predicted event.
//
// Design note. Event-driven MD spends much of its time here, and a binary heap costs O(log N)
// cache-missing steps per update, which grows with N. This is a calendar queue (Brown 1988; the
// form used in EDMD by Marin et al. 1993 and Paul 2007): time is cut into buckets of width w, a
// ring of nb buckets covers one "year" nb*w ahead of the current bucket, and later events wait in
// an overflow list. Each bucket is an unsorted doubly linked list of particle slots, so update()
// is O(1); the minimum is found by scanning the current bucket, which holds a few entries when w
// is about three mean event spacings. The width is re-tuned from the measured event rate at year
// boundaries (a cooling gas slows down by orders of magnitude), so the cost per event does not
// grow with N. Ties are broken by particle index, so the order of simultaneous events is
// deterministic.
//
// Each slot's key, bucket and list links sit together in one 32-byte node, so an update touches
// one cache line for the slot and one per list neighbour (separate arrays cost four). The lists
// take no branches: the end of a list is a sentinel node (index n, never in a list, so writes to
// its links are harmless), and a node's prev names either the node before it or, tagged with
// kHeadTag, the bucket whose head it is. Whether a neighbour exists is a coin flip at three
// entries per bucket, and the branches on it were a tenth of all mispredictions.
//
// Contract: reset(n) gives n slots at +infinity; update(i, t) sets slot i's key (t >= the time of
// the last popped minimum); top() is the slot with the smallest (time, index); tune(now) picks the
// bucket width from the keys present (call it after filling the calendar).

#include <cmath>
#include <cstdint>
#include <vector>

#include "engine/internal/huge_page_allocator.hpp"
#include "engine/never.hpp"
#include "engine/state_bytes.hpp"

namespace vg {

class EventQueue {
  public:
    static constexpr std::uint32_t kNil = 0xffffffffu;
    void reset(std::size_t n);
    void update(std::uint32_t id, double time);
    void tune(double now);
    // Replaces every key at once (after the particle slots were renumbered), keeping the width.
    void assign(const std::vector<double>& keys);
    std::uint32_t top() {
        if (!min_valid_) find_min();
        return min_id_;
    }
    double top_time() { return node_[top()].time; }
    // The runner-up of the last minimum search (kNil if it had none, or if tracking is off): most
    // often the slot popped after top(), so a caller can prefetch its data while it handles top().
    // Off by default: tracking costs about 3% more instructions, which only pays when the slots'
    // data is far out of cache.
    std::uint32_t runner_up() const { return second_id_; }
    void track_runner_up(bool on) {
        track_second_ = on;
        second_id_ = kNil;
    }
    double time_of(std::uint32_t id) const { return node_[id].time; }
    std::size_t size() const { return end_; }
    bool valid() const;  // list and bucket consistency and the minimum (tests, validation mode)
    double bucket_width() const { return width_; }

    // The whole calendar as it is (checkpoints): keys, links, ring position, width and the cached
    // minimum, so a restored calendar makes the same decisions (re-tunes included) bit for bit.
    // load() refuses bytes whose links or positions are inconsistent (valid(), and the ranges).
    void save(ByteWriter& out) const;
    void load(ByteReader& in);

  private:
    static constexpr std::uint32_t kHeadTag = 0x80000000u;  // prev of a list's first node: tag | bucket
    struct alignas(32) Node {
        double time = kNever;
        std::uint32_t next = kNil, prev = kNil;  // next: a node, or end_; prev: a node, or kHeadTag | bucket
        std::uint32_t bucket = kNil;             // ring index, or nb_ for overflow
    };
    static_assert(sizeof(Node) == 32, "a slot's key and links share one 32-byte node");
    bool before(std::uint32_t a, std::uint32_t b) const {
        const double ta = node_[a].time, tb = node_[b].time;
        return ta < tb || (ta == tb && a < b);
    }
    std::uint32_t bucket_for(double t) const;  // ring index, or nb_ for overflow
    // Absolute bucket number of a time. Every bucket decision goes through this one function, so
    // it is monotonic in t, which is all the calendar's ordering needs.
    double bucket_number(double t) const { return std::floor(t * inv_width_); }
    void link(std::uint32_t id, std::uint32_t bucket);
    void unlink(std::uint32_t id);
    void find_min();
    void start_year(std::uint64_t first_bucket);
    void retune(double width);
    void relink_all();  // every slot into the bucket of its key

    BigVector<Node> node_;           // per slot, then the sentinel
    BigVector<std::uint32_t> head_;  // nb_ ring buckets + 1 overflow list; end_ when empty
    std::uint32_t end_ = 0;          // number of slots = index of the sentinel node
    std::uint32_t nb_ = 1;           // ring size, a power of two
    double width_ = 1.0;
    double inv_width_ = 1.0;
    std::uint64_t cur_ = 0;       // absolute index of the current bucket
    std::uint64_t year_end_ = 0;  // first absolute bucket beyond the ring
    std::size_t in_ring_ = 0;     // entries in ring buckets (not in overflow)
    std::uint64_t pops_in_year_ = 0;
    double last_min_time_ = 0.0;
    bool min_valid_ = false;
    std::uint32_t min_id_ = 0;
    std::uint32_t second_id_ = kNil;
    bool track_second_ = false;
};

}  // namespace vg
