// Movie sink: exactly the requested number of frames, read back with libavformat; a valid file of
// the right codec; failures leave no file and no temporary behind.
#include <gtest/gtest.h>

extern "C" {
#include <libswscale/swscale.h>
}

#include <algorithm>
#include <filesystem>
#include <vector>

#include "render/output/movie_sink.hpp"
#include "tests/support/movie_probe.hpp"
#include "tests/support/scratch_dir.hpp"

namespace vg::render {
namespace {

namespace fs = std::filesystem;
using testing::probe_movie;

MovieOptions options(int width, int height, int fps = 30, MovieFormat format = MovieFormat::Mp4H264) {
    MovieOptions o;
    o.width = width;
    o.height = height;
    o.fps = fps;
    o.format = format;
    return o;
}

// A moving bar, so that the encoder has real motion to code.
Image frame(int w, int h, int k) {
    Image img;
    img.resize(w, h);
    for (int y = 0; y < h; ++y) {
        for (int x = 0; x < w; ++x) {
            std::uint8_t* p = img.at(x, y);
            const bool bar = std::abs(x - (k * 7) % w) < 10;
            p[0] = static_cast<std::uint8_t>(bar ? 230 : x * 255 / w);
            p[1] = static_cast<std::uint8_t>(bar ? 40 : y * 255 / h);
            p[2] = 90;
            p[3] = 255;
        }
    }
    return img;
}

// Every test writes into a folder it owns alone (tests/scratch_dir.hpp): ctest runs these tests in
// parallel processes, and the no-temporaries checks must not see another test's file in progress.
std::string out_dir() {
    return vg::testing::test_dir().string();
}
std::string out_path(const std::string& name) {
    return out_dir() + "/" + name;
}

bool no_temporaries(const std::string& dir) {
    for (const auto& e : fs::directory_iterator(dir)) {
        if (e.path().filename().string().find(".tmp-") != std::string::npos) return false;
    }
    return true;
}

void encode(const std::string& path, MovieOptions o, int frames) {
    MovieSink sink(path, o);
    for (int k = 0; k < frames; ++k) sink.push(frame(o.width, o.height, k));
    sink.finish();
    EXPECT_EQ(sink.frames_encoded(), static_cast<std::uint64_t>(frames));
}

TEST(MovieSink, Mp4HasExactlyTheRequestedFrameCount) {
    const std::string path = out_path("count.mp4");
    fs::remove(path);
    encode(path, options(320, 240, 30), 47);
    const auto p = probe_movie(path);
    EXPECT_EQ(p.codec, AV_CODEC_ID_H264);
    EXPECT_EQ(p.packets, 47);
    EXPECT_EQ(p.width, 320);
    EXPECT_EQ(p.height, 240);
    EXPECT_NEAR(p.seconds, 47.0 / 30.0, 1e-6);  // every frame lasts 1/fps, the last one included
    EXPECT_TRUE(no_temporaries(out_dir()));
}

TEST(MovieSink, WebmVp9AndGifAlsoKeepEveryFrame) {
    MovieOptions o = options(160, 120, 25, MovieFormat::WebmVp9);
    encode(out_path("count.webm"), o, 12);
    auto p = probe_movie(out_path("count.webm"));
    EXPECT_EQ(p.codec, AV_CODEC_ID_VP9);
    EXPECT_EQ(p.packets, 12);
    o.format = MovieFormat::Gif;
    encode(out_path("count.gif"), o, 12);
    p = probe_movie(out_path("count.gif"));
    EXPECT_EQ(p.codec, AV_CODEC_ID_GIF);
    EXPECT_EQ(p.packets, 12);
}

// The Y, U and V planes of every frame of a movie, decoded (yuv420p, rows packed).
std::vector<std::vector<std::uint8_t>> decoded_yuv(const std::string& path) {
    std::vector<std::vector<std::uint8_t>> frames;
    AVFormatContext* ctx = nullptr;
    if (avformat_open_input(&ctx, path.c_str(), nullptr, nullptr) < 0) return frames;
    avformat_find_stream_info(ctx, nullptr);
    const int video = av_find_best_stream(ctx, AVMEDIA_TYPE_VIDEO, -1, -1, nullptr, 0);
    const AVCodecParameters* par = ctx->streams[video]->codecpar;
    const AVCodec* decoder = avcodec_find_decoder(par->codec_id);
    AVCodecContext* codec = avcodec_alloc_context3(decoder);
    avcodec_parameters_to_context(codec, par);
    avcodec_open2(codec, decoder, nullptr);
    AVPacket* packet = av_packet_alloc();
    AVFrame* f = av_frame_alloc();
    auto receive = [&] {
        while (avcodec_receive_frame(codec, f) == 0) {
            std::vector<std::uint8_t> planes;
            for (int k = 0; k < 3; ++k) {
                const int w = k == 0 ? f->width : (f->width + 1) / 2,
                          h = k == 0 ? f->height : (f->height + 1) / 2;
                for (int y = 0; y < h; ++y)
                    planes.insert(planes.end(), f->data[k] + y * f->linesize[k],
                                  f->data[k] + y * f->linesize[k] + w);
            }
            frames.push_back(std::move(planes));
        }
    };
    while (av_read_frame(ctx, packet) >= 0) {
        if (packet->stream_index == video && avcodec_send_packet(codec, packet) == 0) receive();
        av_packet_unref(packet);
    }
    avcodec_send_packet(codec, nullptr);
    receive();
    av_frame_free(&f);
    av_packet_free(&packet);
    avcodec_free_context(&codec);
    avformat_close_input(&ctx);
    return frames;
}

// The yuv420p planes the sink encodes for an RGBA frame (the same conversion as movie_sink.cpp).
std::vector<std::uint8_t> encoded_yuv(const Image& img) {
    SwsContext* sws = sws_getContext(img.width, img.height, AV_PIX_FMT_RGBA, img.width, img.height,
                                     AV_PIX_FMT_YUV420P, SWS_BILINEAR, nullptr, nullptr, nullptr);
    const int cw = (img.width + 1) / 2, ch = (img.height + 1) / 2;
    std::vector<std::uint8_t> planes(static_cast<std::size_t>(img.width * img.height + 2 * cw * ch));
    std::uint8_t* dst[3] = {planes.data(), planes.data() + img.width * img.height,
                            planes.data() + img.width * img.height + cw * ch};
    const int dst_stride[3] = {img.width, cw, cw};
    const std::uint8_t* src[1] = {img.rgba.data()};
    const int src_stride[1] = {img.width * 4};
    sws_scale(sws, src, src_stride, 0, img.height, dst, dst_stride);
    sws_freeContext(sws);
    return planes;
}

// --quality 0 used to mean "the default crf": now it is lossless, the decoded picture is exactly the
// one encoded, for H.264 and VP9; without a quality the default crf is lossy.
TEST(MovieSink, QualityZeroIsLosslessAndUnsetIsTheDefault) {
    for (MovieFormat format : {MovieFormat::Mp4H264, MovieFormat::WebmVp9}) {
        const std::string ext = format == MovieFormat::Mp4H264 ? ".mp4" : ".webm";
        MovieOptions o = options(160, 120, 30, format);
        o.quality = 0;
        encode(out_path("lossless" + ext), o, 3);
        o.quality.reset();
        encode(out_path("default" + ext), o, 3);
        const auto lossless = decoded_yuv(out_path("lossless" + ext));
        const auto lossy = decoded_yuv(out_path("default" + ext));
        ASSERT_EQ(lossless.size(), 3u) << ext;
        ASSERT_EQ(lossy.size(), 3u) << ext;
        for (int k = 0; k < 3; ++k) {
            const auto expected = encoded_yuv(frame(160, 120, k));
            EXPECT_TRUE(lossless[static_cast<std::size_t>(k)] == expected) << ext << " frame " << k;
            EXPECT_FALSE(lossy[static_cast<std::size_t>(k)] == expected) << ext << " frame " << k;
        }
    }
}

// The highest levels hold 8192x4352 (H.264: 139264 macroblocks; VP9: 35651584 pixels). libx264 and
// libvpx encode 8192x8192 anyway (x264 warns), into a stream beyond every level.
TEST(MovieSink, SizesBeyondTheCodecsHighestLevelAreRefused) {
    MovieOptions o = options(8192, 8192);
    EXPECT_NE(check_movie_options(o).find("at most 139264 macroblocks"), std::string::npos)
        << check_movie_options(o);
    EXPECT_NE(check_movie_options(o).find("8192x8192 has 262144"), std::string::npos);
    EXPECT_THROW(MovieSink(out_path("huge.mp4"), o), std::invalid_argument);
    o.height = 4368;  // 273 rows of macroblocks
    EXPECT_FALSE(check_movie_options(o).empty());
    for (auto [w, h] : {std::pair{8192, 4352}, {7680, 4320}, {4352, 8192}}) {
        o.width = w;
        o.height = h;
        EXPECT_EQ(check_movie_options(o), "") << w << "x" << h;
    }
    o.format = MovieFormat::WebmVp9;
    EXPECT_EQ(check_movie_options(o), "");
    o.width = o.height = 8192;
    EXPECT_NE(check_movie_options(o).find("at most 35651584 pixels"), std::string::npos)
        << check_movie_options(o);
    o.format = MovieFormat::Gif;  // 65535 a side
    EXPECT_EQ(check_movie_options(o), "");
}

TEST(MovieSink, UnfinishedMovieLeavesNoFile) {
    const std::string path = out_path("abandoned.mp4");
    fs::remove(path);
    {
        MovieSink sink(path, options(160, 120));
        for (int k = 0; k < 5; ++k) sink.push(frame(160, 120, k));
        // destroyed without finish(): e.g. the run failed
    }
    EXPECT_FALSE(fs::exists(path));
    EXPECT_TRUE(no_temporaries(out_dir()));
}

TEST(MovieSink, BadOptionsAndUnwritablePathsAreRefusedUpFront) {
    MovieOptions o = options(321, 240);  // odd width: yuv420p cannot hold it
    EXPECT_FALSE(check_movie_options(o).empty());
    EXPECT_THROW(MovieSink(out_path("odd.mp4"), o), std::invalid_argument);
    o.width = 320;
    o.fps = 0;
    EXPECT_FALSE(check_movie_options(o).empty());
    o.fps = 30;
    EXPECT_TRUE(check_movie_options(o).empty());
    EXPECT_THROW(MovieSink("/nonexistent-folder/x.mp4", o), std::runtime_error);
    EXPECT_FALSE(fs::exists(out_path("odd.mp4")));
    EXPECT_EQ(movie_format_for("a/b.webm"), MovieFormat::WebmVp9);
    EXPECT_EQ(movie_format_for("a/b.avi"), std::nullopt);
}

TEST(MovieSink, FrameOfTheWrongSizeIsAnError) {
    MovieSink sink(out_path("wrong_size.mp4"), options(160, 120));
    sink.push(frame(160, 120, 0));
    sink.push(frame(320, 240, 1));
    EXPECT_THROW(sink.finish(), std::runtime_error);
}

}  // namespace
}  // namespace vg::render

namespace vg::render {
namespace {

// Every decoded frame of a movie as RGBA.
std::vector<Image> decode_movie(const std::string& path) {
    std::vector<Image> frames;
    AVFormatContext* ctx = nullptr;
    if (avformat_open_input(&ctx, path.c_str(), nullptr, nullptr) < 0) return frames;
    avformat_find_stream_info(ctx, nullptr);
    const int video = av_find_best_stream(ctx, AVMEDIA_TYPE_VIDEO, -1, -1, nullptr, 0);
    const AVCodec* decoder = avcodec_find_decoder(ctx->streams[video]->codecpar->codec_id);
    AVCodecContext* dec = avcodec_alloc_context3(decoder);
    avcodec_parameters_to_context(dec, ctx->streams[video]->codecpar);
    avcodec_open2(dec, decoder, nullptr);
    AVPacket* pkt = av_packet_alloc();
    AVFrame* f = av_frame_alloc();
    auto receive = [&] {
        while (avcodec_receive_frame(dec, f) >= 0) {
            Image img;
            img.resize(f->width, f->height);
            SwsContext* sws =
                sws_getContext(f->width, f->height, static_cast<AVPixelFormat>(f->format), f->width,
                               f->height, AV_PIX_FMT_RGBA, SWS_POINT, nullptr, nullptr, nullptr);
            std::uint8_t* dst[1] = {img.rgba.data()};
            const int stride[1] = {f->width * 4};
            sws_scale(sws, f->data, f->linesize, 0, f->height, dst, stride);
            sws_freeContext(sws);
            frames.push_back(std::move(img));
        }
    };
    while (av_read_frame(ctx, pkt) >= 0) {
        if (pkt->stream_index == video && avcodec_send_packet(dec, pkt) >= 0) receive();
        av_packet_unref(pkt);
    }
    avcodec_send_packet(dec, nullptr);
    receive();
    av_frame_free(&f);
    av_packet_free(&pkt);
    avcodec_free_context(&dec);
    avformat_close_input(&ctx);
    return frames;
}

// A renderer-like frame: off-white background, dark ink lines (header text, panel frames), a static
// gradient, and a tab10-blue square that moves by 12 px a frame.
constexpr int kSquare = 10;
Image ui_frame(int w, int h, int k) {
    Image img;
    img.resize(w, h);
    for (int y = 0; y < h; ++y) {
        for (int x = 0; x < w; ++x) {
            std::uint8_t* p = img.at(x, y);
            const std::uint8_t bg[3] = {248, 247, 244};
            const bool ink = y == 5 || x == 3 || (y > 10 && y < 14 && x % 3 == 0);
            const bool gradient = y >= h - 12;
            const bool square = x >= 20 + 12 * k && x < 20 + 12 * k + kSquare && y >= 30 && y < 30 + kSquare;
            for (int c = 0; c < 3; ++c) p[c] = bg[c];
            if (ink) p[0] = p[1] = p[2] = 40;
            if (gradient) {
                p[0] = static_cast<std::uint8_t>(x * 255 / w);
                p[1] = static_cast<std::uint8_t>(255 - x * 255 / w);
                p[2] = 128;
            }
            if (square) {
                p[0] = 31;
                p[1] = 119;
                p[2] = 180;
            }
            p[3] = 255;
        }
    }
    return img;
}

bool in_square(int x, int y, int k) {
    return x >= 20 + 12 * k && x < 20 + 12 * k + kSquare && y >= 30 && y < 30 + kSquare;
}

// From the second frame of a GIF on, every pixel that changed was drawn yellow, and the header
// text, tick labels and panel frames with it. With one palette for the movie, the static parts of
// frame k decode exactly as in frame 0, the UI colours exactly as drawn, and the moving square in its
// own colour wherever it goes.
TEST(MovieSink, GifStaticPartsOfEveryFrameEqualFrameZeroAndColoursAreTrue) {
    const std::string path = out_path("colours.gif");
    const int w = 120, h = 64, n = 6;
    {
        MovieSink sink(path, options(w, h, 10, MovieFormat::Gif));
        for (int k = 0; k < n; ++k) sink.push(ui_frame(w, h, k));
        sink.finish();
    }
    const std::vector<Image> frames = decode_movie(path);
    ASSERT_EQ(frames.size(), static_cast<std::size_t>(n));
    const Image& first = frames[0];
    const Image drawn = ui_frame(w, h, 0);
    for (int y = 0; y < h; ++y) {
        for (int x = 0; x < w; ++x) {
            if (y < h - 12) {  // UI colours (not the gradient): exact
                for (int c = 0; c < 3; ++c) ASSERT_EQ(first.at(x, y)[c], drawn.at(x, y)[c]) << x << "," << y;
            }
        }
    }
    for (int k = 1; k < n; ++k) {
        int static_pixels = 0;
        for (int y = 0; y < h; ++y) {
            for (int x = 0; x < w; ++x) {
                const std::uint8_t* a = frames[static_cast<std::size_t>(k)].at(x, y);
                if (in_square(x, y, k)) {
                    EXPECT_EQ(a[0], 31);
                    EXPECT_EQ(a[1], 119);
                    EXPECT_EQ(a[2], 180);
                } else if (!in_square(x, y, 0)) {
                    ++static_pixels;
                    const std::uint8_t* b = first.at(x, y);
                    ASSERT_TRUE(a[0] == b[0] && a[1] == b[1] && a[2] == b[2])
                        << "frame " << k << " pixel " << x << "," << y << " changed: " << int(a[0]) << " "
                        << int(a[1]) << " " << int(a[2]) << " vs " << int(b[0]) << " " << int(b[1]) << " "
                        << int(b[2]);
                } else {  // uncovered by the square: back to the background
                    EXPECT_EQ(a[0], 248);
                    EXPECT_EQ(a[1], 247);
                    EXPECT_EQ(a[2], 244);
                }
            }
        }
        EXPECT_GT(static_pixels, w * h / 2);
    }
}

}  // namespace
}  // namespace vg::render
