// Movie sink: exactly the requested number of frames, read back with libavformat; a valid file of
// the right codec; failures leave no file and no temporary behind.
#include <gtest/gtest.h>

#include <filesystem>

#include "movie_probe.hpp"
#include "render/frame_sinks.hpp"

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
    encode(path, options(320, 240, 30), 47);
    const auto p = probe_movie(path);
    EXPECT_EQ(p.codec, AV_CODEC_ID_H264);
    EXPECT_EQ(p.packets, 47);
    EXPECT_EQ(p.width, 320);
    EXPECT_EQ(p.height, 240);
    EXPECT_NEAR(p.seconds, 47.0 / 30.0, 1e-6);  // every frame lasts 1/fps, the last one included
    EXPECT_TRUE(no_temporaries(out_dir("count.mp4")));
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

TEST(MovieSink, UnfinishedMovieLeavesNoFile) {
    const std::string path = out_path("abandoned.mp4");
    fs::remove(path);
    {
        MovieSink sink(path, options(160, 120));
        for (int k = 0; k < 5; ++k) sink.push(frame(160, 120, k));
        // destroyed without finish(): e.g. the run failed
    }
    EXPECT_FALSE(fs::exists(path));
    EXPECT_TRUE(no_temporaries(out_dir("abandoned.mp4")));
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
