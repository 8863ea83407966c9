#pragma once
// A bounded FIFO between one producer thread and one consumer thread (engine -> renderer,
// renderer -> frame writers). When full, push() either blocks until there is room (every item is
// delivered, in order) or drops the new item (the producer never waits); dropped items are counted.
// close() ends the stream: pop() returns nothing once the queue is closed and drained.

#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <deque>
#include <mutex>
#include <optional>

namespace vg::render {

enum class FullQueue { Block, Drop };

template <class T>
class BoundedQueue {
  public:
    explicit BoundedQueue(std::size_t capacity, FullQueue policy = FullQueue::Block)
        : capacity_(capacity == 0 ? 1 : capacity), policy_(policy) {}

    // Returns false when the item was dropped (Drop policy, queue full) or the queue is closed.
    bool push(T item) { return push(std::move(item), policy_); }
    // The same with this item's own policy (a Drop stream's last item must still arrive).
    bool push(T item, FullQueue policy) {
        std::unique_lock lock(mutex_);
        if (policy == FullQueue::Block) {
            not_full_.wait(lock, [&] { return items_.size() < capacity_ || closed_; });
        } else if (items_.size() >= capacity_) {
            ++dropped_;
            return false;
        }
        if (closed_) return false;
        items_.push_back(std::move(item));
        ++pushed_;
        lock.unlock();
        not_empty_.notify_one();
        return true;
    }

    // Drop-style push that keeps a refused item: moves from `item` only when it is accepted.
    bool offer(T& item) {
        std::unique_lock lock(mutex_);
        if (closed_) return false;
        if (items_.size() >= capacity_) {
            ++dropped_;
            return false;
        }
        items_.push_back(std::move(item));
        ++pushed_;
        lock.unlock();
        not_empty_.notify_one();
        return true;
    }

    // Blocks until an item is available; nothing once the queue is closed and empty.
    std::optional<T> pop() {
        std::unique_lock lock(mutex_);
        not_empty_.wait(lock, [&] { return !items_.empty() || closed_; });
        if (items_.empty()) return std::nullopt;
        T item = std::move(items_.front());
        items_.pop_front();
        lock.unlock();
        not_full_.notify_one();
        return item;
    }

    // No more pushes; wakes everyone. Items already queued are still delivered.
    void close() {
        {
            std::lock_guard lock(mutex_);
            closed_ = true;
        }
        not_full_.notify_all();
        not_empty_.notify_all();
    }

    std::uint64_t pushed() const {
        std::lock_guard lock(mutex_);
        return pushed_;
    }
    std::uint64_t dropped() const {
        std::lock_guard lock(mutex_);
        return dropped_;
    }
    std::size_t capacity() const { return capacity_; }

  private:
    const std::size_t capacity_;
    const FullQueue policy_;
    mutable std::mutex mutex_;
    std::condition_variable not_full_, not_empty_;
    std::deque<T> items_;
    bool closed_ = false;
    std::uint64_t pushed_ = 0, dropped_ = 0;
};

}  // namespace vg::render
