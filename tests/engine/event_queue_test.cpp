// The event calendar keeps exactly one key per particle and always yields the earliest.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "engine/never.hpp"
#include "engine/rng.hpp"
#include "internal/event_queue.hpp"

TEST(EventQueue, TopIsAlwaysTheSmallestKeyUnderRandomUpdates) {
    vg::EventQueue q;
    const std::uint32_t n = 1000;
    q.reset(n);
    std::vector<double> key(n, vg::kNever);
    vg::Rng rng(3);
    for (int step = 0; step < 20000; ++step) {
        const auto id = static_cast<std::uint32_t>(rng.next_u64() % n);
        // At or after the present minimum, as the calendar's contract asks (event_queue.hpp).
        const double now = step == 0 ? 0.0 : q.top_time();
        key[id] = (std::isinf(now) ? 0.0 : now) + rng.uniform() * 100.0;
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
        if (step % 997 == 0) next = vg::kNever;
        if (step % 1013 == 0) next = last;  // simultaneous event
        key[top] = next;
        q.update(top, next);
        if (step % 5003 == 0) {  // a slot that had no event gets one again
            const auto inf = std::find(key.begin(), key.end(), vg::kNever);
            if (inf != key.end()) {
                *inf = last + scale;
                q.update(static_cast<std::uint32_t>(inf - key.begin()), *inf);
            }
        }
    }
    EXPECT_TRUE(q.valid());
    EXPECT_GT(q.bucket_width(), 100.0 * w0);  // re-tuned to the slower rate
}

TEST(EventQueue, RunnerUpIsTheNextMinimumAndTrackingDoesNotChangeTheOrder) {
    // The runner-up (a prefetch hint at large N) is the second-earliest key whenever the minimum
    // was searched for; a pop that reschedules past it therefore makes it the next top. Tracking it
    // must not change which slot is the minimum.
    vg::EventQueue tracked, plain;
    const std::uint32_t n = 2000;
    tracked.reset(n);
    plain.reset(n);
    tracked.track_runner_up(true);
    vg::Rng rng(29);
    std::vector<double> key(n);
    for (std::uint32_t i = 0; i < n; ++i) {
        key[i] = rng.uniform();
        tracked.update(i, key[i]);
        plain.update(i, key[i]);
    }
    tracked.tune(0.0);
    plain.tune(0.0);
    int hinted = 0;
    for (int step = 0; step < 100000; ++step) {
        const std::uint32_t top = tracked.top();
        ASSERT_EQ(top, plain.top()) << "step " << step;
        const std::uint32_t hint = tracked.runner_up();
        ASSERT_TRUE(hint == vg::EventQueue::kNil || hint < n);
        double next = key[top] - std::log(rng.uniform_pos());
        if (step % 101 == 0) next = key[top];  // simultaneous: ties by index
        key[top] = next;
        tracked.update(top, next);
        plain.update(top, next);
        if (hint != vg::EventQueue::kNil && hint != top &&
            (next > key[hint] || (next == key[hint] && top > hint))) {
            ASSERT_EQ(tracked.top(), hint) << "step " << step;
            ++hinted;
        }
    }
    EXPECT_GT(hinted, 50000);  // most pops have a runner-up in the same bucket
    EXPECT_TRUE(tracked.valid());
}
