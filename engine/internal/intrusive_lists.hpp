#pragma once
// Many doubly linked lists threaded through per-element index arrays: each element is in at most
// one list at a time; push_front and remove are O(1), never allocate and take no branches. The
// cell list (one list per cell) is built on it. The calendar queue threads the same kind of lists
// through its own nodes instead, so that a slot's key and links share a cache line
// (event_queue.hpp).
//
// Layout: one array of links holds every element's next (indices 0..n-1), a sentinel that ends
// every list (index n = end()), then the list heads (n+1+list). An element's prev is the index of
// the link that points to it, its predecessor's next or its list's head, so removal rewrites that
// link without asking which kind it is; the sentinel's own prev absorbs the writes for the last
// element. Whether a neighbour exists is a coin flip at half an element per list, and branching
// on it mispredicted.

#include <algorithm>
#include <cstdint>
#include <vector>

#include "engine/assert.hpp"
#include "engine/internal/huge_page_allocator.hpp"
#include "engine/state_bytes.hpp"

namespace vg {

class IntrusiveLists {
  public:
    void reset(std::size_t lists, std::size_t elements) {
        end_ = static_cast<std::uint32_t>(elements);
        link_.assign(elements + 1 + lists, end_);
        prev_.assign(elements + 1, end_);
    }
    void clear() { std::fill(link_.begin() + end_ + 1, link_.end(), end_); }  // empties every list

    void push_front(std::uint32_t id, std::uint32_t list) {
        VG_ASSERT(id < end_ && end_ + 1 + list < link_.size(), "push_front: element and list exist");
        const std::uint32_t head = end_ + 1 + list;
        const std::uint32_t h = link_[head];
        link_[id] = h;
        prev_[id] = head;
        prev_[h] = id;  // the sentinel's, if the list was empty
        link_[head] = id;
    }
    // Takes id out of the list that holds it (its links know which).
    void remove(std::uint32_t id) {
        VG_ASSERT(id < end_ && linked(id), "remove: the element is in a list");
        const std::uint32_t q = link_[id];
        link_[prev_[id]] = q;
        prev_[q] = prev_[id];
    }

    std::uint32_t end() const { return end_; }  // what next() and head() give past a list's end
    std::uint32_t head(std::uint32_t list) const { return link_[end_ + 1 + list]; }
    std::uint32_t next(std::uint32_t id) const { return link_[id]; }
    const std::uint32_t* next_data() const { return link_.data(); }
    const std::uint32_t* head_data() const { return link_.data() + end_ + 1; }
    // The links around id agree that it is in a list: the link before it points to it, and the
    // element after it (if any) names it as its prev. A contract check, O(1).
    bool linked(std::uint32_t id) const {
        const std::uint32_t q = link_[id];
        return link_[prev_[id]] == id && (q == end_ || prev_[q] == id);
    }

    // The links as they are (checkpoints): load() takes them for the same numbers of lists and
    // elements as reset() gave, and checks that every link names an element, the sentinel or a head,
    // and that the lists are consistent, holding every element once (each element's neighbours point back to
    // it, no cycles).
    void save(ByteWriter& out) const {
        out.put_values(link_);
        out.put_values(prev_);
    }
    void load(ByteReader& in) {
        const std::size_t links = link_.size(), prevs = prev_.size();
        in.get_values(link_, "cell list links", links);
        in.get_values(prev_, "cell list back links", prevs);
        for (std::uint32_t v : link_)
            if (v > end_) throw StateError("cell list: a link names no element");
        // Walk every list: each element at most once, each one's back link the link that named it.
        std::vector<char> seen(end_, 0);
        for (std::size_t h = end_ + 1; h < link_.size(); ++h)
            for (std::uint32_t at = static_cast<std::uint32_t>(h), id = link_[h]; id != end_;
                 at = id, id = link_[id]) {
                if (seen[id] || prev_[id] != at) throw StateError("cell list: the lists are inconsistent");
                seen[id] = 1;
            }
        for (char c : seen)
            if (!c) throw StateError("cell list: an element is in no list");
    }

  private:
    std::uint32_t end_ = 0;
    BigVector<std::uint32_t> link_, prev_;
};

}  // namespace vg
