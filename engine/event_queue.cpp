#include "engine/event_queue.hpp"

namespace vg {

void EventQueue::reset(std::size_t n) {
    heap_.resize(n);
    pos_.resize(n);
    for (std::size_t k = 0; k < n; ++k) {
        heap_[k] = Node{std::numeric_limits<double>::infinity(), static_cast<std::uint32_t>(k)};
        pos_[k] = static_cast<std::uint32_t>(k);
    }
}

void EventQueue::update(std::uint32_t id, double time) {
    const std::size_t k = pos_[id];
    const double old = heap_[k].time;
    heap_[k].time = time;
    if (time < old) sift_up(k);
    else sift_down(k);
}

void EventQueue::sift_up(std::size_t k) {
    const Node node = heap_[k];
    while (k > 0) {
        const std::size_t parent = (k - 1) / 2;
        if (!before(node, heap_[parent])) break;
        heap_[k] = heap_[parent];
        pos_[heap_[k].id] = static_cast<std::uint32_t>(k);
        k = parent;
    }
    heap_[k] = node;
    pos_[node.id] = static_cast<std::uint32_t>(k);
}

void EventQueue::sift_down(std::size_t k) {
    const std::size_t n = heap_.size();
    const Node node = heap_[k];
    for (;;) {
        std::size_t child = 2 * k + 1;
        if (child >= n) break;
        if (child + 1 < n && before(heap_[child + 1], heap_[child])) ++child;
        if (!before(heap_[child], node)) break;
        heap_[k] = heap_[child];
        pos_[heap_[k].id] = static_cast<std::uint32_t>(k);
        k = child;
    }
    heap_[k] = node;
    pos_[node.id] = static_cast<std::uint32_t>(k);
}

bool EventQueue::valid() const {
    for (std::size_t k = 0; k < heap_.size(); ++k) {
        if (pos_[heap_[k].id] != k) return false;
        if (k > 0 && before(heap_[k], heap_[(k - 1) / 2])) return false;
    }
    return true;
}

}  // namespace vg
