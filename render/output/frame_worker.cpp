#include "render/output/frame_worker.hpp"

namespace vg::render {

FrameWorker::FrameWorker(std::size_t queue_capacity, Write write)
    : write_(std::move(write)), queue_(queue_capacity, FullQueue::Block), thread_([this] { run(); }) {}

FrameWorker::~FrameWorker() {
    queue_.close();
    if (thread_.joinable()) thread_.join();
}

void FrameWorker::run() {
    while (auto frame = queue_.pop()) {
        if (failed_) continue;  // drain so that the producer never blocks forever
        try {
            write_(*frame);
            ++written_;
        } catch (...) {
            error_ = std::current_exception();
            failed_ = true;
        }
    }
}

void FrameWorker::push(Image frame) {
    if (failed_) finish();
    queue_.push(std::move(frame));
}

void FrameWorker::finish() {
    queue_.close();
    if (thread_.joinable()) thread_.join();
    if (error_) std::rethrow_exception(error_);
}

}  // namespace vg::render
