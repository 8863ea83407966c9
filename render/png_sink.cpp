#include <atomic>
#include <cstdio>

#include "render/frame_sinks.hpp"
#include "render/png_io.hpp"

namespace vg::render {

std::string frame_path(const std::string& directory, std::uint64_t index) {
    char name[32];
    std::snprintf(name, sizeof name, "%06llu.png", static_cast<unsigned long long>(index));
    return directory + "/" + name;
}

PngSequenceSink::PngSequenceSink(std::string directory, std::size_t queue_capacity)
    : directory_(std::move(directory)), queue_(queue_capacity, FullQueue::Block), worker_([this] { run(); }) {}

PngSequenceSink::~PngSequenceSink() {
    queue_.close();
    if (worker_.joinable()) worker_.join();
}

void PngSequenceSink::run() {
    std::uint64_t index = 0;
    while (auto frame = queue_.pop()) {
        if (failed_) continue;  // drain so that the producer never blocks forever
        try {
            write_png(frame_path(directory_, index++), *frame, kFastPngLevel);
            ++written_;
        } catch (...) {
            error_ = std::current_exception();
            failed_ = true;
        }
    }
}

void PngSequenceSink::push(Image frame) {
    if (failed_) finish();
    queue_.push(std::move(frame));
}

void PngSequenceSink::finish() {
    queue_.close();
    if (worker_.joinable()) worker_.join();
    if (error_) std::rethrow_exception(error_);
}

}  // namespace vg::render
