// Movie encoding with the FFmpeg libraries (libavformat, libavcodec, libswscale). Each packet gets
// its duration before av_packet_rescale_ts, otherwise the MP4 muxer drops the last frame.
#include "render/output/movie_sink.hpp"

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/imgutils.h>
#include <libavutil/opt.h>
#include <libswscale/swscale.h>
}

#include <cstring>
#include <filesystem>
#include <optional>
#include <stdexcept>

#include "fileio/atomic_file.hpp"
#include "render/output/gif_palette.hpp"

namespace vg::render {
namespace {

std::string av_error(int code) {
    char buf[AV_ERROR_MAX_STRING_SIZE] = {};
    av_strerror(code, buf, sizeof buf);
    return buf;
}

void check(int code, const std::string& what) {
    if (code < 0) throw std::runtime_error(what + ": " + av_error(code));
}

// The largest frames of the highest levels (6.2) of each codec. libx264 and libvpx encode larger
// ones (x264 only warns, "frame MB size > level limit"), but the stream is then beyond every level,
// and players that check levels (hardware decoders, browsers) refuse it. H.264 counts 16x16
// macroblocks (Table A-1, MaxFS); VP9 counts luma samples (Annex A, MaxPicSize). Both allow
// 8192x4352, e.g. 7680x4320 (8K UHD).
constexpr long long kH264MaxMacroblocks = 139264;
constexpr long long kVp9MaxPixels = 35651584;

long long macroblocks(int width, int height) {
    return static_cast<long long>((width + 15) / 16) * ((height + 15) / 16);
}

// Empty, or why the codec's levels cannot hold a frame of this size.
std::string level_problem(const MovieOptions& o) {
    const std::string size = std::to_string(o.width) + "x" + std::to_string(o.height);
    if (o.format == MovieFormat::Mp4H264 && macroblocks(o.width, o.height) > kH264MaxMacroblocks) {
        return "an H.264 frame holds at most " + std::to_string(kH264MaxMacroblocks) +
               " macroblocks of 16x16 pixels (level 6.2, e.g. 8192x4352 or 7680x4320), " + size + " has " +
               std::to_string(macroblocks(o.width, o.height)) + "; lower --size, or use .gif";
    }
    const long long pixels = static_cast<long long>(o.width) * o.height;
    if (o.format == MovieFormat::WebmVp9 && pixels > kVp9MaxPixels) {
        return "a VP9 frame holds at most " + std::to_string(kVp9MaxPixels) +
               " pixels (level 6.2, e.g. 8192x4352 or 7680x4320), " + size + " has " +
               std::to_string(pixels) + "; lower --size, or use .gif";
    }
    return {};
}

}  // namespace

std::optional<MovieFormat> movie_format_for(const std::string& path) {
    const std::string ext = std::filesystem::path(path).extension().string();
    return value_of(kMovieExtensions, std::string_view(ext));
}

std::string check_movie_options(const MovieOptions& o) {
    if (o.fps < 1 || o.fps > 240)
        return "--fps must be an integer from 1 to 240, got " + std::to_string(o.fps);
    // GIF frame delays are whole hundredths of a second, and players show delays under 2/100 s as
    // 10/100 s: above 50 fps a GIF plays slowly, above 100 FFmpeg cannot write it at all.
    if (o.format == MovieFormat::Gif && o.fps > 50) {
        return "a GIF plays at most 50 frames per second, got --fps " + std::to_string(o.fps) +
               " (lower --fps, or use .mp4 or .webm)";
    }
    if (o.width < 16 || o.height < 16 || o.width > 8192 || o.height > 8192) {
        return "movie size " + std::to_string(o.width) + "x" + std::to_string(o.height) +
               " is outside 16..8192";
    }
    if (std::string problem = level_problem(o); !problem.empty()) return problem;
    if (o.format != MovieFormat::Gif && (o.width % 2 != 0 || o.height % 2 != 0)) {
        return "MP4 and WebM need an even width and height, got " + std::to_string(o.width) + "x" +
               std::to_string(o.height);
    }
    if (o.quality) {
        if (o.format == MovieFormat::Gif) return "a GIF has no constant-rate factor: drop --quality";
        // x264 takes at most 51 for 8-bit video and silently clamps above it.
        const int top = o.format == MovieFormat::Mp4H264 ? 51 : 63;
        if (*o.quality < 0 || *o.quality > top) {
            return "--quality (the constant-rate factor) must be 0..51 for MP4 (H.264), 0..63 for WebM "
                   "(VP9), "
                   "got " +
                   std::to_string(*o.quality);
        }
    }
    return {};
}

struct MovieSink::Encoder {
    AVFormatContext* format = nullptr;
    AVCodecContext* codec = nullptr;
    AVStream* stream = nullptr;
    AVFrame* frame = nullptr;
    AVPacket* packet = nullptr;
    SwsContext* sws = nullptr;              // RGBA -> YUV (MP4, WebM)
    std::optional<GifPalette> gif_palette;  // GIF: one palette for the movie, from its first frame
    bool gif = false;
    std::unique_ptr<fileio::AtomicFile> file;  // the movie's temporary name, renamed by finish()
    std::int64_t next_pts = 0;

    Encoder(const std::string& path, const MovieOptions& o) {
        try {
            open(path, o);
        } catch (...) {
            release();  // a half-built encoder: free what exists and remove the temporary file
            throw;
        }
    }
    ~Encoder() { release(); }
    Encoder(const Encoder&) = delete;
    Encoder& operator=(const Encoder&) = delete;

    void open(const std::string& path, const MovieOptions& o) {
        if (const std::string problem = check_movie_options(o); !problem.empty())
            throw std::invalid_argument(problem);
        av_log_set_level(AV_LOG_ERROR);  // the encoders are chatty; errors still reach stderr
        file = std::make_unique<fileio::AtomicFile>(path);
        const std::string& temporary = file->temporary();
        const char* muxer = o.format == MovieFormat::Mp4H264   ? "mp4"
                            : o.format == MovieFormat::WebmVp9 ? "webm"
                                                               : "gif";
        check(avformat_alloc_output_context2(&format, nullptr, muxer, temporary.c_str()),
              "no " + std::string(muxer) + " muxer");
        const AVCodec* encoder = nullptr;
        AVPixelFormat pix = AV_PIX_FMT_YUV420P;
        switch (o.format) {
            case MovieFormat::Mp4H264:
                encoder = avcodec_find_encoder_by_name("libx264");
                break;
            case MovieFormat::WebmVp9:
                encoder = avcodec_find_encoder_by_name("libvpx-vp9");
                break;
            case MovieFormat::Gif:
                encoder = avcodec_find_encoder(AV_CODEC_ID_GIF);
                pix = AV_PIX_FMT_PAL8;  // quantised here (gif_palette.hpp), not by swscale's 3-3-2
                gif = true;
                break;
        }
        if (encoder == nullptr)
            throw std::runtime_error(std::string("this FFmpeg has no encoder for ") + muxer);
        stream = avformat_new_stream(format, nullptr);
        codec = avcodec_alloc_context3(encoder);
        if (stream == nullptr || codec == nullptr)
            throw std::runtime_error("out of memory opening the encoder");
        codec->width = o.width;
        codec->height = o.height;
        codec->time_base = AVRational{1, o.fps};
        codec->framerate = AVRational{o.fps, 1};
        codec->pix_fmt = pix;
        codec->gop_size = 2 * o.fps;
        if (format->oformat->flags & AVFMT_GLOBALHEADER) codec->flags |= AV_CODEC_FLAG_GLOBAL_HEADER;
        AVDictionary* opts = nullptr;
        if (o.format == MovieFormat::Mp4H264) {
            av_dict_set(&opts, "preset", o.preset.c_str(), 0);
            av_dict_set(&opts, "crf", std::to_string(o.quality.value_or(23)).c_str(), 0);  // 0: lossless
        } else if (o.format == MovieFormat::WebmVp9) {
            codec->bit_rate = 0;
            av_dict_set(&opts, "deadline", "realtime", 0);
            av_dict_set(&opts, "cpu-used", "8", 0);
            av_dict_set(&opts, "row-mt", "1", 0);
            av_dict_set(&opts, "crf", std::to_string(o.quality.value_or(33)).c_str(), 0);
            if (o.quality == 0) av_dict_set(&opts, "lossless", "1", 0);  // crf 0 already is; say it
        }
        const int opened = avcodec_open2(codec, encoder, &opts);
        av_dict_free(&opts);
        check(opened, std::string("cannot open the ") + encoder->name + " encoder");
        check(avcodec_parameters_from_context(stream->codecpar, codec), "encoder parameters");
        stream->time_base = codec->time_base;

        frame = av_frame_alloc();
        packet = av_packet_alloc();
        if (frame == nullptr || packet == nullptr)
            throw std::runtime_error("out of memory opening the encoder");
        frame->format = pix;
        frame->width = o.width;
        frame->height = o.height;
        check(av_frame_get_buffer(frame, 0), "frame buffer");
        if (!gif) {
            sws = sws_getContext(o.width, o.height, AV_PIX_FMT_RGBA, o.width, o.height, pix, SWS_BILINEAR,
                                 nullptr, nullptr, nullptr);
            if (sws == nullptr) throw std::runtime_error("no RGBA to video pixel format conversion");
        }
        if (!(format->oformat->flags & AVFMT_NOFILE)) {
            check(avio_open(&format->pb, temporary.c_str(), AVIO_FLAG_WRITE),
                  "cannot write the movie next to " + path + " (folder missing or not writable)");
        }
        check(avformat_write_header(format, nullptr), "cannot start the movie file");
    }

    void release() {
        sws_freeContext(sws);
        sws = nullptr;
        av_packet_free(&packet);
        av_frame_free(&frame);
        avcodec_free_context(&codec);
        if (format != nullptr) {
            if (format->pb != nullptr) avio_closep(&format->pb);
            avformat_free_context(format);
            format = nullptr;
        }
        file.reset();  // closed above; removes the temporary unless finish() committed it
    }

    void drain() {
        for (;;) {
            const int r = avcodec_receive_packet(codec, packet);
            if (r == AVERROR(EAGAIN) || r == AVERROR_EOF) return;
            check(r, "encoding a frame");
            packet->duration = 1;  // one frame, in codec time base; before rescaling
            av_packet_rescale_ts(packet, codec->time_base, stream->time_base);
            packet->stream_index = stream->index;
            check(av_interleaved_write_frame(format, packet), "writing the movie");
        }
    }

    void encode(const Image& image) {
        if (image.width != codec->width || image.height != codec->height) {
            throw std::runtime_error("frame of " + std::to_string(image.width) + "x" +
                                     std::to_string(image.height) + " for a movie of " +
                                     std::to_string(codec->width) + "x" + std::to_string(codec->height));
        }
        check(av_frame_make_writable(frame), "frame buffer");
        if (gif) {
            if (!gif_palette) gif_palette.emplace(image);
            gif_palette->quantise(image, frame->data[0], frame->linesize[0]);
            std::memcpy(frame->data[1], gif_palette->entries().data(), 256 * sizeof(std::uint32_t));
        } else {
            const std::uint8_t* src[1] = {image.rgba.data()};
            const int stride[1] = {image.width * 4};
            sws_scale(sws, src, stride, 0, image.height, frame->data, frame->linesize);
        }
        frame->pts = next_pts++;
        check(avcodec_send_frame(codec, frame), "encoding a frame");
        drain();
    }

    void finish() {
        check(avcodec_send_frame(codec, nullptr), "flushing the encoder");
        drain();
        check(av_write_trailer(format), "finishing the movie");
        if (format->pb != nullptr) avio_closep(&format->pb);
        file->commit();
    }
};

MovieSink::MovieSink(std::string path, const MovieOptions& options, std::size_t queue_capacity)
    : path_(std::move(path)),
      encoder_(std::make_unique<Encoder>(path_, options)),
      worker_(queue_capacity, [this](const Image& frame) { encoder_->encode(frame); }) {}

// The worker stops first; without finish() the encoder's destructor then removes the temporary
// file: no half-written movie.
MovieSink::~MovieSink() = default;

void MovieSink::finish() {
    worker_.finish();
    if (!finished_) {
        finished_ = true;
        encoder_->finish();
    }
}

}  // namespace vg::render
