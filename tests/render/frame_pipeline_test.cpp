// The renderer's threads: the frame worker behind every sink, and the whole pipeline of `vibrogas
// render` in small (the engine on the stream's thread, the renderer on this one, PNG and movie
// sinks on their workers). These run under ThreadSanitizer in scripts/test.sh (label "threads").
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <filesystem>
#include <stdexcept>
#include <thread>
#include <vector>

#include "engine/world.hpp"
#include "render/draw/renderer.hpp"
#include "render/output/frame_worker.hpp"
#include "render/output/movie_sink.hpp"
#include "render/output/png_sink.hpp"
#include "render/stream/frame_stream.hpp"
#include "tests/support/context_test.hpp"
#include "tests/support/scratch_dir.hpp"

namespace vg::render {
namespace {

namespace fs = std::filesystem;

Image numbered(int k) {
    Image image;
    image.resize(2, 1);
    image.rgba[0] = static_cast<std::uint8_t>(k);
    return image;
}

// Frames reach the writer in the order they were pushed, on the worker's thread, and finish()
// returns once every one is written, with a queue much shorter than the run (the producer blocks).
TEST(FrameWorker, WritesEveryFrameInOrderOnItsOwnThread) {
    std::vector<int> seen;
    std::thread::id writer_thread;
    FrameWorker worker(2, [&](const Image& frame) {
        writer_thread = std::this_thread::get_id();
        seen.push_back(frame.rgba[0]);
        if (seen.size() % 16 == 0) std::this_thread::sleep_for(std::chrono::milliseconds(1));  // a slow disk
    });
    for (int k = 0; k < 200; ++k) worker.push(numbered(k));
    worker.finish();
    EXPECT_EQ(worker.written(), 200u);
    ASSERT_EQ(seen.size(), 200u);
    for (int k = 0; k < 200; ++k) ASSERT_EQ(seen[static_cast<std::size_t>(k)], k % 256) << "frame " << k;
    EXPECT_NE(writer_thread, std::this_thread::get_id());
}

// After a failed write the worker keeps draining, so a producer pushing into a full queue never
// blocks forever; the error comes back from push() or finish(), never lost.
TEST(FrameWorker, AFailedWriteIsRethrownAndThePushesAfterItNeverHang) {
    std::atomic<int> calls{0};
    FrameWorker worker(1, [&](const Image&) {
        if (++calls == 3) throw std::runtime_error("disk full");
    });
    bool thrown = false;
    try {
        for (int k = 0; k < 500; ++k) worker.push(numbered(k));
        worker.finish();
    } catch (const std::runtime_error& e) {
        thrown = true;
        EXPECT_STREQ(e.what(), "disk full");
    }
    EXPECT_TRUE(thrown);
    EXPECT_EQ(worker.written(), 2u) << "nothing written after the failure";
    EXPECT_EQ(calls.load(), 3) << "frames after a failure are drained, not written";
}

class FramePipeline : public testing::ContextTest {};

// `vibrogas render`'s threads together: every frame the engine thread produces is rendered in order
// and reaches both sinks, the last one included.
TEST_F(FramePipeline, EveryStreamedFrameIsRenderedIntoBothSinks) {
    constexpr std::uint64_t kFrames = 12;
    WorldDef def;
    def.species[0].count = 40;
    def.eta0 = 0.1;
    def.alpha_all = 0.9;
    def.bottom.kind = WallKind::Sawtooth;
    def.top.kind = WallKind::Elastic;
    def.seed = 3;
    World world(def);
    SnapshotStream stream(
        [&](std::uint64_t k, Snapshot& out) {
            if (k >= kFrames) return false;
            world.advance_to(0.1 * static_cast<double>(k));
            world.fill_snapshot(out);
            return true;
        },
        2, FullQueue::Block);

    const fs::path dir = vg::testing::scratch_dir();
    RendererOptions options;
    options.width = 128;
    options.height = 96;
    Renderer renderer(options);
    fs::create_directories(dir / "frames");
    PngSequenceSink frames((dir / "frames").string(), 2);
    MovieOptions movie;
    movie.width = options.width;
    movie.height = options.height;
    MovieSink sink((dir / "movie.mp4").string(), movie, 2);
    std::uint64_t expected = 0;
    Image image;
    while (auto s = stream.next()) {
        ASSERT_EQ(s->index, expected++);
        renderer.render(s->frame, FrameInfo{}, PlotPanels{}, image);
        frames.push(image);
        sink.push(image);
    }
    frames.finish();
    sink.finish();
    EXPECT_EQ(expected, kFrames);
    EXPECT_EQ(frames.written(), kFrames);
    EXPECT_EQ(sink.frames_encoded(), kFrames);
    EXPECT_TRUE(fs::exists(frame_path((dir / "frames").string(), kFrames - 1)));
    EXPECT_TRUE(fs::exists(dir / "movie.mp4"));
    fs::remove_all(dir);
}

}  // namespace
}  // namespace vg::render
