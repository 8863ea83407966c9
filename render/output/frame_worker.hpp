#pragma once
// Internal: the worker thread behind a frame sink. Frames pushed from the renderer thread wait in a
// bounded (blocking) queue and are handed to `write` in order on the worker. After the first error
// the worker keeps draining, so the producer never blocks forever, and the error is rethrown by
// the next push() or by finish().

#include <atomic>
#include <cstdint>
#include <exception>
#include <functional>
#include <thread>

#include "render/output/image.hpp"
#include "render/stream/bounded_queue.hpp"

namespace vg::render {

class FrameWorker {
  public:
    using Write = std::function<void(const Image&)>;
    FrameWorker(std::size_t queue_capacity, Write write);
    ~FrameWorker();  // closes the queue and waits for the frames already in it
    FrameWorker(const FrameWorker&) = delete;
    FrameWorker& operator=(const FrameWorker&) = delete;

    void push(Image frame);  // throws the worker's error, if it has failed
    void finish();           // waits for every frame to be written; throws the first error
    std::uint64_t written() const { return written_; }

  private:
    void run();
    Write write_;
    BoundedQueue<Image> queue_;
    std::exception_ptr error_;
    std::atomic<std::uint64_t> written_{0};
    std::atomic<bool> failed_{false};
    std::thread thread_;  // last: the thread starts once everything it touches exists
};

}  // namespace vg::render
