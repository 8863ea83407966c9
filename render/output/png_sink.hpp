#pragma once
// The PNG sequence sink: frames compressed and written on the sink's worker thread
// (frame_worker.hpp), so PNG compression overlaps with simulating and rendering the next frame.
// finish() waits for the worker and reports its first error.

#include <cstdint>
#include <string>

#include "render/output/frame_worker.hpp"
#include "render/output/image.hpp"
#include "render/output/png_io.hpp"

namespace vg::render {

// Writes each frame as DIR/000000.png, DIR/000001.png, ... (fast zlib level), atomically.
class PngSequenceSink {
  public:
    // Every frame carries `text` as PNG text chunks (png_io.hpp).
    explicit PngSequenceSink(std::string directory, std::size_t queue_capacity = 4, PngText text = {});
    PngSequenceSink(const PngSequenceSink&) = delete;
    PngSequenceSink& operator=(const PngSequenceSink&) = delete;

    void push(Image frame) { worker_.push(std::move(frame)); }  // throws the worker's error, if it has failed
    void finish() { worker_.finish(); }  // waits for every frame to be on disk; throws the first error
    std::uint64_t written() const { return worker_.written(); }

  private:
    std::string directory_;
    PngText text_;
    FrameWorker worker_;
};

// The path of frame `index` in a sequence folder: "DIR/000042.png".
std::string frame_path(const std::string& directory, std::uint64_t index);

}  // namespace vg::render
