// The event calendar keeps exactly one key per particle and always yields the earliest.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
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

TEST(EventQueue, PopsInTimeOrderWhileTheEventRateChangesByOrdersOfMagnitude) {
    // Like a cooling gas: the mean time between a slot's events grows 10^4-fold, then a burst of
    // simultaneous and never-happening (+inf) keys; the calendar must re-tune and stay exact.
    vg::EventQueue q;
    const std::uint32_t n = 500;
    q.reset(n);
    std::vector<double> key(n);
    vg::Rng rng(17);
    for (std::uint32_t i = 0; i < n; ++i) {
        key[i] = rng.uniform();
        q.update(i, key[i]);
    }
    q.tune(0.0);
    const double w0 = q.bucket_width();
    double last = 0.0, scale = 1.0;
    for (int step = 0; step < 200000; ++step) {
        const std::uint32_t top = q.top();
        const auto it = std::min_element(key.begin(), key.end());
        ASSERT_EQ(key[top], *it) << "step " << step;
        ASSERT_GE(key[top], last);
        last = key[top];
        if (step % 20000 == 19999) scale *= 10.0;
        double next = last - scale * std::log(rng.uniform_pos());
        if (step % 997 == 0) next = std::numeric_limits<double>::infinity();
        if (step % 1013 == 0) next = last;  // simultaneous event
        key[top] = next;
        q.update(top, next);
        if (step % 5003 == 0) {  // a slot that had no event gets one again
            const auto inf = std::find(key.begin(), key.end(), std::numeric_limits<double>::infinity());
            if (inf != key.end()) {
                *inf = last + scale;
                q.update(static_cast<std::uint32_t>(inf - key.begin()), *inf);
            }
        }
    }
    EXPECT_TRUE(q.valid());
    EXPECT_GT(q.bucket_width(), 100.0 * w0);  // re-tuned to the slower rate
}
