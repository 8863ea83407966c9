#pragma once
// The movie sink: frames encoded by FFmpeg on the sink's worker thread (frame_worker.hpp), so video
// encoding overlaps with simulating and rendering the next frame. finish() waits for the worker and
// reports its first error; a sink destroyed without finish() leaves no partial movie behind.

#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "engine/enum_names.hpp"
#include "render/output/frame_worker.hpp"
#include "render/output/image.hpp"

namespace vg::render {

enum class MovieFormat {
    Mp4H264,  // H.264 (libx264) in MP4, yuv420p: the default
    WebmVp9,  // VP9 (libvpx) in WebM
    Gif,      // animated GIF, one 256-colour palette for the movie (gif_palette.hpp)
};

struct MovieOptions {
    MovieFormat format = MovieFormat::Mp4H264;
    int width = 1280, height = 720;  // must match the frames; even for MP4 and WebM
    int fps = 30;
    // Constant-rate factor, lower = better: 0 (lossless) to 51 for H.264, to 63 for VP9; unset = 23
    // for H.264, 33 for VP9. A GIF has none. Lossless is of the YUV 4:2:0 picture the RGB frame
    // is converted to.
    std::optional<int> quality;
    std::string preset = "veryfast";  // x264 speed preset
};

// The format implied by a file name's extension; nothing for any other.
inline constexpr Choice<MovieFormat> kMovieExtensions[] = {
    {".mp4", MovieFormat::Mp4H264}, {".webm", MovieFormat::WebmVp9}, {".gif", MovieFormat::Gif}};
std::optional<MovieFormat> movie_format_for(const std::string& path);

// Checks options before any work: returns a one-line problem or an empty string.
std::string check_movie_options(const MovieOptions& options);

// Encodes frames into a movie at `path`, written under a temporary name and renamed by finish():
// every pushed frame is one video frame with a duration of 1/fps.
class MovieSink {
  public:
    MovieSink(std::string path, const MovieOptions& options, std::size_t queue_capacity = 4);  // throws
    ~MovieSink();
    MovieSink(const MovieSink&) = delete;
    MovieSink& operator=(const MovieSink&) = delete;

    void push(Image frame) {
        worker_.push(std::move(frame));
    }               // throws the encoder's error, if it has failed
    void finish();  // flushes the encoder, writes the trailer, renames; throws on failure
    std::uint64_t frames_encoded() const { return worker_.written(); }

  private:
    struct Encoder;
    std::string path_;
    std::unique_ptr<Encoder> encoder_;
    FrameWorker worker_;  // after encoder_: stopped before the encoder is destroyed
    bool finished_ = false;
};

}  // namespace vg::render
