// The explorer's engine side (Simulation): parameter changes mid-run, each followed by a full
// validation of the world, with the energy account E(t) - E(0) = injected + driven - dissipated +
// (potential energy a gravity change gives) consistent across every change.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <thread>

#include "app/explore/engine_thread.hpp"
#include "app/explore/simulation.hpp"
#include "app/run_file/run_file.hpp"

namespace vg::app::explore {
namespace {

const char* const kGas = R"(seed = 11
[particles]
n = 250
[box]
eta0 = 0.06
[restitution]
alpha = 0.9
)";

TEST(ExploreSimulation, ChangesMidRunKeepTheWorldValidAndTheEnergyAccountConsistent) {
    Simulation sim(parse_run_file(kGas, "gas.toml", {}));
    std::vector<std::string> overrides;
    EngineFrame f;
    auto change = [&](const std::string& assignment) {
        overrides.push_back(assignment);
        const RunFile next = parse_run_file(kGas, "gas.toml", overrides);
        sim.apply(cmd::ApplyLive{live_parameters(resolve(next.world)), next, assignment});
        sim.world().validate();  // no overlap, every disk in its cell, the calendar consistent
        sim.advance(5.0, 4);
        sim.world().validate();
        sim.fill(f);
        EXPECT_LT(std::abs(f.energy_residual), 1e-9) << assignment;
        EXPECT_EQ(f.window_start, f.log.back().time) << assignment;  // each change starts a window
    };
    sim.advance(10.0, 4);
    change("restitution.alpha=0.6");
    change("walls.bottom.kind=thermal");
    change("walls.top.kind=elastic");
    change("gravity=0.1");
    change("walls.bottom.temperature=3");
    change("driving.kind=white_noise");
    change("gravity=0.0");
    change("restitution.alpha_t=0.2");
    ASSERT_EQ(f.log.size(), 8u);
    EXPECT_EQ(f.log[0].time, 10.0);
    EXPECT_EQ(f.log[7].time, 45.0);
    EXPECT_EQ(f.definition.gravity, 0.0);
    EXPECT_EQ(f.definition.alpha_t[0], 0.2);
    EXPECT_EQ(sim.world().counters().validations, 8u);  // one full validation per change
}

}  // namespace
}  // namespace vg::app::explore

namespace vg::app::explore {
namespace {

// Waits (up to 20 s) for a published frame that satisfies `ok`.
template <class Ok>
std::optional<EngineFrame> wait_for(Engine& engine, Ok ok) {
    const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(20);
    while (std::chrono::steady_clock::now() < until) {
        engine.rethrow_failure();
        if (auto f = engine.take(); f && ok(*f)) return f;
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    return std::nullopt;
}

TEST(ExploreEngineThread, RunsOnItsOwnAppliesQueuedChangesAtABoundaryAndStopsWhenPaused) {
    const RunFile run = parse_run_file(kGas, "gas.toml", {});
    Engine engine(run, EngineMode::Threaded);
    engine.set_playing(true);
    const auto moving = wait_for(engine, [](const EngineFrame& f) { return f.live.snapshot.time > 5.0; });
    ASSERT_TRUE(moving.has_value()) << "the engine thread did not advance";
    const RunFile next = parse_run_file(kGas, "gas.toml", {"restitution.alpha=0.7"});
    engine.post(cmd::ApplyLive{live_parameters(resolve(next.world)), next, "restitution.alpha = 0.7"});
    const auto changed = wait_for(engine, [](const EngineFrame& f) { return !f.log.empty(); });
    ASSERT_TRUE(changed.has_value());
    EXPECT_GE(changed->log[0].time, moving->live.snapshot.time);  // applied after it was asked for
    EXPECT_EQ(changed->definition.alpha[0], 0.7);
    EXPECT_LT(std::abs(changed->energy_residual), 1e-9);
    engine.set_playing(false);
    std::this_thread::sleep_for(std::chrono::milliseconds(100));  // the chunk under way ends
    const auto a = wait_for(engine, [](const EngineFrame&) { return true; });
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    const auto b = wait_for(engine, [](const EngineFrame&) { return true; });
    ASSERT_TRUE(a && b);
    EXPECT_EQ(a->live.snapshot.time, b->live.snapshot.time);  // paused: frames still come, time waits
}

}  // namespace
}  // namespace vg::app::explore
