// Streaming between the engine thread and the renderer: in blocking mode every snapshot arrives,
// in production order, identical to a serial run; in drop mode the producer never waits and what
// arrives is still in order.
#include <gtest/gtest.h>

#include <chrono>
#include <thread>

#include "engine/world.hpp"
#include "render/stream/bounded_queue.hpp"
#include "render/stream/frame_stream.hpp"

namespace vg::render {
namespace {

TEST(BoundedQueue, BlockingModeDeliversEverythingInOrder) {
    BoundedQueue<int> q(3, FullQueue::Block);
    constexpr int kCount = 5000;
    std::thread producer([&] {
        for (int k = 0; k < kCount; ++k) EXPECT_TRUE(q.push(k));
        q.close();
    });
    int expected = 0;
    while (auto v = q.pop()) {
        ASSERT_EQ(*v, expected);
        ++expected;
        if (expected % 500 == 0) std::this_thread::sleep_for(std::chrono::milliseconds(2));  // slow consumer
    }
    producer.join();
    EXPECT_EQ(expected, kCount);
    EXPECT_EQ(q.dropped(), 0u);
}

TEST(BoundedQueue, DropModeNeverBlocksAndKeepsOrder) {
    BoundedQueue<int> q(2, FullQueue::Drop);
    constexpr int kCount = 2000;
    int accepted = 0;
    for (int k = 0; k < kCount; ++k) accepted += q.push(k) ? 1 : 0;  // nobody consumes: must not block
    EXPECT_EQ(accepted, 2);
    EXPECT_EQ(q.dropped(), static_cast<std::uint64_t>(kCount - 2));
    q.close();
    EXPECT_EQ(*q.pop(), 0);
    EXPECT_EQ(*q.pop(), 1);
    EXPECT_FALSE(q.pop().has_value());
}

WorldDef small_world() {
    WorldDef def;
    def.species[0].count = 60;
    def.eta0 = 0.1;
    def.alpha_all = 0.95;
    def.bottom.kind = WallKind::Sawtooth;
    def.top.kind = WallKind::Elastic;
    def.seed = 11;
    return def;
}

TEST(SnapshotStream, EngineThreadAndRendererAgreeOnOrderAndLoseNothing) {
    constexpr std::uint64_t kFrames = 40;
    constexpr double kDt = 0.25;
    World world(small_world());
    SnapshotStream stream(
        [&](std::uint64_t k, Snapshot& out) {
            if (k >= kFrames) return false;
            world.advance_to(static_cast<double>(k) * kDt);
            world.fill_snapshot(out);
            return true;
        },
        2, FullQueue::Block);

    World serial(small_world());  // the same run, on this thread, for comparison
    std::uint64_t received = 0;
    while (auto s = stream.next()) {
        serial.advance_to(static_cast<double>(received) * kDt);
        const Snapshot expected = serial.snapshot();
        ASSERT_EQ(s->index, received) << "frame " << received << " out of order";
        ASSERT_EQ(s->frame.time, static_cast<double>(received) * kDt)
            << "frame " << received << " out of order";
        ASSERT_EQ(s->frame.position, expected.position) << "frame " << received;
        ASSERT_EQ(s->frame.counters.collisions, expected.counters.collisions);
        ++received;
        if (received % 8 == 0) std::this_thread::sleep_for(std::chrono::milliseconds(5));  // a slow renderer
    }
    EXPECT_EQ(received, kFrames);
    EXPECT_EQ(stream.dropped(), 0u);
}

// Drop mode: the renderer sees an increasing subsequence, each frame with its own number (so a
// movie can keep its timing), and always the last frame, the end state of the render.
TEST(SnapshotStream, DropModeDeliversAnIncreasingSubsequenceEndingWithTheLastFrame) {
    constexpr std::uint64_t kFrames = 200;
    SnapshotStream stream(
        [&](std::uint64_t k, Snapshot& out) {
            if (k >= kFrames) return false;
            out.time = static_cast<double>(k);
            return true;
        },
        1, FullQueue::Drop);
    double last = -1;
    std::uint64_t received = 0, last_index = 0;
    while (auto s = stream.next()) {
        EXPECT_GT(s->frame.time, last);
        EXPECT_EQ(s->frame.time, static_cast<double>(s->index));
        last = s->frame.time;
        last_index = s->index;
        ++received;
        std::this_thread::sleep_for(std::chrono::microseconds(200));
    }
    EXPECT_GT(stream.dropped(), 0u) << "the test needs a renderer slower than the producer";
    EXPECT_EQ(last_index, kFrames - 1);
    EXPECT_EQ(received + stream.dropped(), kFrames);
}

TEST(SnapshotStream, ProducerErrorReachesTheRenderer) {
    SnapshotStream stream(
        [](std::uint64_t k, Snapshot& out) {
            if (k == 3) throw EngineError("overlap at t = 3");
            out.time = static_cast<double>(k);
            return true;
        },
        8);
    int received = 0;
    EXPECT_THROW(
        {
            while (stream.next()) ++received;
        },
        EngineError);
    EXPECT_EQ(received, 3);
}

}  // namespace
}  // namespace vg::render
