// The event calendar keeps exactly one key per particle and always yields the earliest.
#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

#include "engine/event_queue.hpp"
#include "engine/rng.hpp"

TEST(EventQueue, TopIsAlwaysTheSmallestKeyUnderRandomUpdates) {
    vg::EventQueue q;
    const std::uint32_t n = 1000;
    q.reset(n);
    std::vector<double> key(n, std::numeric_limits<double>::infinity());
    vg::Rng rng(3);
    for (int step = 0; step < 20000; ++step) {
        const auto id = static_cast<std::uint32_t>(rng.next_u64() % n);
        key[id] = rng.uniform() * 100.0;
        q.update(id, key[id]);
        const auto it = std::min_element(key.begin(), key.end());
        ASSERT_EQ(q.top_time(), *it);
        ASSERT_EQ(q.top(), static_cast<std::uint32_t>(it - key.begin()));
    }
    EXPECT_TRUE(q.valid());
}

TEST(EventQueue, TiesBreakByParticleIndex) {
    vg::EventQueue q;
    q.reset(4);
    q.update(3, 1.0);
    q.update(1, 1.0);
    q.update(2, 1.0);
    EXPECT_EQ(q.top(), 1u);
}
