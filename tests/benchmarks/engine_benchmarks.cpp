// Google Benchmark suite for the engine: the physics kernels, the event calendar and whole event
// loops at the sizes of the speed targets (README, Performance). Benchmarks, not tests:
// nothing here asserts a time. Run: build/tests/benchmarks/vibrogas_benchmarks
// (--benchmark_filter=World to run only the event loops).
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdint>
#include <vector>

#include "engine/kernels/collision_law.hpp"
#include "engine/kernels/pair_time.hpp"
#include "engine/rng.hpp"
#include "engine/world.hpp"
#include "internal/event_queue.hpp"
#include "tests/support/test_worlds.hpp"

namespace {

double exponential(vg::Rng& rng) {
    return -std::log(rng.uniform_pos());
}

// Random relative positions at 1-3 diameters and relative velocities, half of them approaching,
// as the pair scan meets them.
struct PairSample {
    std::vector<vg::Vec2> dr, dv;
    explicit PairSample(std::size_t n) {
        vg::Rng rng(1);
        for (std::size_t k = 0; k < n; ++k) {
            dr.push_back({1.0 + 2.0 * rng.uniform(), 2.0 * rng.uniform() - 1.0});
            dv.push_back({rng.normal(), rng.normal()});
        }
    }
};

void BM_PairCollisionTime(benchmark::State& state) {
    const PairSample s(4096);
    std::size_t k = 0;
    for (auto _ : state) {
        benchmark::DoNotOptimize(vg::pair_collision_time(s.dr[k], s.dv[k], 1.0));
        k = (k + 1) & 4095;
    }
    state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_PairCollisionTime);

void BM_CollideSmooth(benchmark::State& state) {
    const vg::PairState pre{{1.0, 0.2}, {-0.5, 0.1}, 0.0, 0.0};
    const vg::Vec2 n{0.8, 0.6};
    for (auto _ : state) benchmark::DoNotOptimize(vg::collide_smooth(pre, n, 1.0, 2.0, 0.9));
    state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_CollideSmooth);

void BM_CollideRough(benchmark::State& state) {
    const vg::PairState pre{{1.0, 0.2}, {-0.5, 0.1}, 0.3, -0.7};
    const vg::Vec2 n{0.8, 0.6};
    const vg::PairParams law{1.0, 2.0, 1.0, 1.4, 0.125, 0.49, 0.9, 0.4};
    for (auto _ : state) benchmark::DoNotOptimize(vg::collide_rough(pre, n, law));
    state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_CollideRough);

// The calendar as the event loop uses it: pop the earliest slot and give it a new, later key.
void BM_EventQueuePopAndReschedule(benchmark::State& state) {
    const auto n = static_cast<std::uint32_t>(state.range(0));
    vg::EventQueue q;
    q.reset(n);
    vg::Rng rng(2);
    for (std::uint32_t i = 0; i < n; ++i) q.update(i, exponential(rng));
    q.tune(0.0);
    for (auto _ : state) {
        const std::uint32_t i = q.top();
        q.update(i, q.time_of(i) + exponential(rng));
    }
    state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_EventQueuePopAndReschedule)->Arg(1000)->Arg(100000)->Arg(1000000);

// Whole event loops. Each iteration resolves 10^4 pair collisions; the rate is reported as
// collisions per second (CPU time), together with events per collision.
void run_world(benchmark::State& state, const vg::WorldDef& def) {
    vg::World w(def);
    w.advance_collisions(w.size() * 5);  // melt the start, fill the caches (untimed)
    const vg::Counters c0 = w.counters();
    constexpr std::uint64_t kPerIteration = 10000;
    for (auto _ : state) w.advance_collisions(kPerIteration);
    const vg::Counters& c1 = w.counters();
    const auto collisions = static_cast<double>(c1.collisions - c0.collisions);
    state.counters["collisions_per_s"] = benchmark::Counter(collisions, benchmark::Counter::kIsRate);
    state.counters["events_per_collision"] = static_cast<double>(c1.events - c0.events) / collisions;
}

void BM_WorldPeriodicElastic(benchmark::State& state) {
    run_world(state, vg::testing::periodic_gas(static_cast<std::size_t>(state.range(0)),
                                               static_cast<double>(state.range(1)) / 100.0, 1.0, 1));
}
// (N, 100 eta): the targets are (1e5, 0.3), (1e4, 0.05) and the growth from 1e4 to 1e6 at 0.3.
BENCHMARK(BM_WorldPeriodicElastic)
    ->Args({10000, 30})
    ->Args({100000, 30})
    ->Args({1000000, 30})
    ->Args({10000, 5})
    ->Unit(benchmark::kMillisecond);

// The paper's gas: N = 500, eta0 = 0.04, alpha = 0.9, two sawtooth walls with v0 = 1.
void BM_WorldVibratedPaperGas(benchmark::State& state) {
    vg::WorldDef d;
    d.species[0].count = 500;
    d.eta0 = 0.04;
    d.alpha_all = 0.9;
    run_world(state, d);
}
BENCHMARK(BM_WorldVibratedPaperGas)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
