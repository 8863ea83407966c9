#pragma once
// Streaming from the engine to the renderer: the producer (normally "advance the World by one
// frame interval and fill a Snapshot") runs on its own thread and pushes into a bounded queue; the
// renderer pulls with next(). A full queue blocks the engine (every frame rendered, the default)
// or drops the new frame (the engine never waits) as chosen.

#include <atomic>
#include <cstdint>
#include <exception>
#include <functional>
#include <optional>
#include <thread>

#include "engine/snapshot.hpp"
#include "render/bounded_queue.hpp"

namespace vg::render {

class SnapshotStream {
public:
    // Fills snapshot number `frame` (0, 1, 2, ...); returns false when there is no such frame.
    using Producer = std::function<bool(std::uint64_t frame, Snapshot& out)>;

    SnapshotStream(Producer producer, std::size_t capacity, FullQueue policy = FullQueue::Block)
        : queue_(capacity, policy), producer_(std::move(producer)), thread_([this] { run(); }) {}

    // Stops the producer after its current frame and joins it.
    ~SnapshotStream() {
        stop_ = true;
        queue_.close();
        if (thread_.joinable()) thread_.join();
    }
    SnapshotStream(const SnapshotStream&) = delete;
    SnapshotStream& operator=(const SnapshotStream&) = delete;

    // The next snapshot in production order; nothing at the end. Rethrows the producer's exception
    // (an EngineError, say) once the frames before it have been delivered.
    std::optional<Snapshot> next() {
        auto s = queue_.pop();
        if (!s && error_) std::rethrow_exception(error_);
        return s;
    }

    std::uint64_t dropped() const { return queue_.dropped(); }
    std::uint64_t produced() const { return produced_; }

private:
    void run() {
        try {
            for (std::uint64_t k = 0; !stop_; ++k) {
                Snapshot s;
                if (!producer_(k, s)) break;
                ++produced_;
                queue_.push(std::move(s));
            }
        } catch (...) {
            error_ = std::current_exception();
        }
        queue_.close();
    }

    BoundedQueue<Snapshot> queue_;
    Producer producer_;
    std::exception_ptr error_;  // written by the producer thread before close(), read after
    std::atomic<bool> stop_{false};
    std::atomic<std::uint64_t> produced_{0};
    std::thread thread_;
};

}  // namespace vg::render
