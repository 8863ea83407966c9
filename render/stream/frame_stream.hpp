#pragma once
// Streaming from the engine to the renderer: the producer (normally "advance the World by one
// frame interval and fill a Snapshot") runs on its own thread and pushes into a bounded queue; the
// renderer pulls with next(). A full queue blocks the engine (every frame rendered, the default)
// or drops the new frame (the engine never waits) as chosen; the last frame is never dropped (it is
// the end state a render shows), and next() says which frame number it delivers, so a consumer
// can tell where frames are missing.

#include <atomic>
#include <cstdint>
#include <exception>
#include <functional>
#include <optional>
#include <thread>

#include "engine/snapshot.hpp"
#include "render/stream/bounded_queue.hpp"

namespace vg::render {

// Frame is what one tick carries: a Snapshot, or a Snapshot with the running observables.
template <class Frame>
class FrameStream {
  public:
    // Fills frame number `frame` (0, 1, 2, ...); returns false when there is no such frame.
    using Producer = std::function<bool(std::uint64_t frame, Frame& out)>;

    FrameStream(Producer producer, std::size_t capacity, FullQueue policy = FullQueue::Block)
        : policy_(policy),
          queue_(capacity, policy),
          producer_(std::move(producer)),
          thread_([this] { run(); }) {}

    // Stops the producer after its current frame and joins it.
    ~FrameStream() {
        stop_ = true;
        queue_.close();
        if (thread_.joinable()) thread_.join();
    }
    FrameStream(const FrameStream&) = delete;
    FrameStream& operator=(const FrameStream&) = delete;

    struct Numbered {
        std::uint64_t index;  // the producer's frame number
        Frame frame;
    };

    // The next frame in production order; nothing at the end. Rethrows the producer's exception
    // (an EngineError, say) once the frames before it have been delivered.
    std::optional<Numbered> next() {
        auto s = queue_.pop();
        if (!s && error_) std::rethrow_exception(error_);
        return s;
    }

    std::uint64_t dropped() const { return queue_.dropped() - redelivered_; }
    std::uint64_t produced() const { return produced_; }

  private:
    void run() {
        // A dropped frame is kept until the next one is made: if it was the last, it is delivered
        // after all, waiting for room.
        std::optional<Numbered> dropped;
        try {
            for (std::uint64_t k = 0; !stop_; ++k) {
                Numbered s{k, Frame{}};
                if (!producer_(k, s.frame)) break;
                ++produced_;
                dropped.reset();
                if (policy_ == FullQueue::Drop) {
                    if (!queue_.offer(s)) dropped = std::move(s);
                } else {
                    queue_.push(std::move(s));
                }
            }
            if (dropped && !stop_ && queue_.push(std::move(*dropped), FullQueue::Block)) redelivered_ = 1;
        } catch (...) {
            error_ = std::current_exception();
        }
        queue_.close();
    }

    FullQueue policy_;
    BoundedQueue<Numbered> queue_;
    Producer producer_;
    std::exception_ptr error_;  // written by the producer thread before close(), read after
    std::atomic<bool> stop_{false};
    std::atomic<std::uint64_t> produced_{0};
    std::atomic<std::uint64_t> redelivered_{0};  // 1 once a dropped last frame was delivered after all
    std::thread thread_;
};

using SnapshotStream = FrameStream<Snapshot>;

}  // namespace vg::render
