// Movie sink: exactly the requested number of frames, read back with libavformat; a valid file of
// the right codec; failures leave no file and no temporary behind.
#include <gtest/gtest.h>

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
}

#include <filesystem>

#include "render/frame_sinks.hpp"

namespace vg::render {
namespace {

namespace fs = std::filesystem;

struct Probe {
    int packets = 0;
    AVCodecID codec = AV_CODEC_ID_NONE;
    int width = 0, height = 0;
    double seconds = 0;
};

Probe probe(const std::string& path) {
    Probe p;
    AVFormatContext* ctx = nullptr;
    if (avformat_open_input(&ctx, path.c_str(), nullptr, nullptr) < 0) return p;
    avformat_find_stream_info(ctx, nullptr);
    const int video = av_find_best_stream(ctx, AVMEDIA_TYPE_VIDEO, -1, -1, nullptr, 0);
    if (video >= 0) {
        p.codec = ctx->streams[video]->codecpar->codec_id;
        p.width = ctx->streams[video]->codecpar->width;
        p.height = ctx->streams[video]->codecpar->height;
        AVPacket* pkt = av_packet_alloc();
        std::int64_t end = 0;
        while (av_read_frame(ctx, pkt) >= 0) {
            if (pkt->stream_index == video) {
                ++p.packets;
                end = std::max(end, pkt->pts + pkt->duration);
            }
            av_packet_unref(pkt);
        }
        av_packet_free(&pkt);
        p.seconds = static_cast<double>(end) * av_q2d(ctx->streams[video]->time_base);
    }
    avformat_close_input(&ctx);
    return p;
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

// Each file in a folder of its own: ctest runs these tests in parallel processes, and the
// no-temporaries checks must not see another test's file in progress.
std::string out_dir(const std::string& name) {
    const std::string dir = std::string(VIBROGAS_TEST_OUTPUT_DIR) + "/movie_" + fs::path(name).stem().string();
    fs::create_directories(dir);
    return dir;
}
std::string out_path(const std::string& name) { return out_dir(name) + "/" + name; }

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
    MovieOptions o;
    o.width = 320;
    o.height = 240;
    o.fps = 30;
    encode(path, o, 47);
    const Probe p = probe(path);
    EXPECT_EQ(p.codec, AV_CODEC_ID_H264);
    EXPECT_EQ(p.packets, 47);
    EXPECT_EQ(p.width, 320);
    EXPECT_EQ(p.height, 240);
    EXPECT_NEAR(p.seconds, 47.0 / 30.0, 1e-6);  // every frame lasts 1/fps, the last one included
    EXPECT_TRUE(no_temporaries(out_dir("count.mp4")));
}

TEST(MovieSink, WebmVp9AndGifAlsoKeepEveryFrame) {
    MovieOptions o;
    o.width = 160;
    o.height = 120;
    o.fps = 25;
    o.format = MovieFormat::WebmVp9;
    encode(out_path("count.webm"), o, 12);
    Probe p = probe(out_path("count.webm"));
    EXPECT_EQ(p.codec, AV_CODEC_ID_VP9);
    EXPECT_EQ(p.packets, 12);
    o.format = MovieFormat::Gif;
    encode(out_path("count.gif"), o, 12);
    p = probe(out_path("count.gif"));
    EXPECT_EQ(p.codec, AV_CODEC_ID_GIF);
    EXPECT_EQ(p.packets, 12);
}

TEST(MovieSink, UnfinishedMovieLeavesNoFile) {
    const std::string path = out_path("abandoned.mp4");
    fs::remove(path);
    {
        MovieOptions o;
        o.width = 160;
        o.height = 120;
        MovieSink sink(path, o);
        for (int k = 0; k < 5; ++k) sink.push(frame(160, 120, k));
        // destroyed without finish(): e.g. the run failed
    }
    EXPECT_FALSE(fs::exists(path));
    EXPECT_TRUE(no_temporaries(out_dir("abandoned.mp4")));
}

TEST(MovieSink, BadOptionsAndUnwritablePathsAreRefusedUpFront) {
    MovieOptions o;
    o.width = 321;  // odd: yuv420p cannot hold it
    o.height = 240;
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
    MovieOptions o;
    o.width = 160;
    o.height = 120;
    MovieSink sink(out_path("wrong_size.mp4"), o);
    sink.push(frame(160, 120, 0));
    sink.push(frame(320, 240, 1));
    EXPECT_THROW(sink.finish(), std::runtime_error);
}

}  // namespace
}  // namespace vg::render
