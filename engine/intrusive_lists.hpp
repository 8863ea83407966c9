#pragma once
// Many doubly linked lists threaded through per-element index arrays: each element is in at most
// one list at a time; push_front and remove are O(1) and never allocate. The cell list (one list
// per cell) is built on it. The calendar queue threads the same kind of lists through its own
// nodes instead, so that a slot's key and links share a cache line (event_queue.hpp).

#include <algorithm>
#include <cstdint>
#include <vector>

#include "engine/huge_page_allocator.hpp"

namespace vg {

class IntrusiveLists {
public:
    static constexpr std::uint32_t kNone = 0xffffffffu;

    void reset(std::size_t lists, std::size_t elements) {
        head_.assign(lists, kNone);
        next_.assign(elements, kNone);
        prev_.assign(elements, kNone);
    }
    void clear() { std::fill(head_.begin(), head_.end(), kNone); }  // empties every list

    void push_front(std::uint32_t id, std::uint32_t list) {
        const std::uint32_t h = head_[list];
        next_[id] = h;
        prev_[id] = kNone;
        if (h != kNone) prev_[h] = id;
        head_[list] = id;
    }
    // `list` must be the list that holds id.
    void remove(std::uint32_t id, std::uint32_t list) {
        const std::uint32_t p = prev_[id], q = next_[id];
        if (p != kNone) next_[p] = q;
        else head_[list] = q;
        if (q != kNone) prev_[q] = p;
    }

    std::uint32_t head(std::uint32_t list) const { return head_[list]; }
    std::uint32_t next(std::uint32_t id) const { return next_[id]; }
    std::uint32_t prev(std::uint32_t id) const { return prev_[id]; }
    const std::uint32_t* next_data() const { return next_.data(); }
    const std::uint32_t* head_data() const { return head_.data(); }

private:
    BigVector<std::uint32_t> head_, next_, prev_;
};

}  // namespace vg
