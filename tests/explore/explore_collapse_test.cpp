// An inelastic collapse in the explorer (issue 16): the engine's EngineError stops the world, not the
// session. Threaded (a person at the controls, a browser), the engine goes on answering: the frame says
// why it stopped, play and step are refused with that reason, and a change of a parameter (which
// rebuilds the world: a World that threw is never continued) or a restart brings it back, in compare
// mode both worlds at one time. Scripted, the collapse still fails the script with its message.
#include <gtest/gtest.h>

#include <chrono>
#include <sstream>
#include <thread>

#include "app/cli_errors.hpp"
#include "app/explore/engine_thread.hpp"
#include "app/explore/script.hpp"
#include "app/explore/simulation.hpp"
#include "app/run_file/run_file.hpp"
#include "tests/support/explore_fixture.hpp"

namespace vg::app::explore {
namespace {

// 300 disks on a lattice at eta0 = 0.5 in a periodic box, alpha = 0.3: an inelastic collapse at
// t = 4.515 (the engine's stalled-clock guard: "the clock stopped at t = ...: ... an inelastic
// collapse ..."), about 1 s of compute, the same at every run (a fixed seed).
const char* const kCollapsing = R"(seed = 7
[particles]
n = 300
[box]
eta0 = 0.5
[restitution]
alpha = 0.3
[walls]
kind = "periodic"
[initial]
placement = "lattice"
)";

using clock = std::chrono::steady_clock;
using vg::testing::ExploreTest;

template <class Ok>
std::optional<EngineFrame> wait_for(Engine& engine, Ok ok) {
    const auto until = clock::now() + std::chrono::seconds(30);
    while (clock::now() < until) {
        engine.rethrow_failure();
        if (auto f = engine.take(); f && ok(*f)) return f;
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    return std::nullopt;
}

RunFile collapsing(const std::vector<std::string>& overrides = {}) {
    return parse_run_file(kCollapsing, "collapse.toml", overrides);
}

TEST(ExploreCollapse, TheEngineThreadStopsTheWorldAndGoesOnAnsweringUntilALiveChangeRebuildsIt) {
    Engine engine(collapsing(), EngineMode::Threaded);
    engine.set_playing(true);
    const auto stopped = wait_for(engine, [](const EngineFrame& f) { return f.stopped.has_value(); });
    ASSERT_TRUE(stopped.has_value()) << "no collapse within 30 s";
    EXPECT_NE(stopped->stopped->reason.find("inelastic collapse"), std::string::npos)
        << stopped->stopped->reason;
    EXPECT_NE(stopped->stopped->reason.find("t = 4.51"), std::string::npos) << stopped->stopped->reason;
    EXPECT_EQ(stopped->stopped->time, stopped->live.snapshot.time);
    EXPECT_GT(stopped->stopped->time, 0.0);
    ASSERT_TRUE(engine.stopped().has_value());
    EXPECT_EQ(engine.stopped()->reason, stopped->stopped->reason);

    // Stopped, time stays where it stopped, frames still come, a step is refused with the reason.
    engine.post(cmd::Step{});
    const auto later = wait_for(engine, [](const EngineFrame&) { return true; });
    ASSERT_TRUE(later.has_value());
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    const auto errors = engine.take_errors();
    ASSERT_EQ(errors.size(), 1u);
    EXPECT_NE(errors[0].find("inelastic collapse"), std::string::npos) << errors[0];
    const auto again = wait_for(engine, [](const EngineFrame&) { return true; });
    ASSERT_TRUE(again.has_value());
    EXPECT_EQ(again->live.snapshot.time, stopped->live.snapshot.time);
    EXPECT_TRUE(again->stopped.has_value());

    // A live change (alpha = 0.9) rebuilds the world from time 0 with it, and time runs again.
    const RunFile next = collapsing({"restitution.alpha=0.9"});
    engine.post(cmd::ApplyLive{live_parameters(resolve(next.world)), next, "restitution.alpha = 0.9"});
    EXPECT_FALSE(engine.stopped().has_value()) << "a queued restart is not a stopped world";
    const auto moving = wait_for(engine, [&](const EngineFrame& f) {
        return f.world_id != stopped->world_id && f.live.snapshot.time > 2.0 * stopped->stopped->time;
    });
    ASSERT_TRUE(moving.has_value()) << "the world did not run again after alpha = 0.9";
    EXPECT_FALSE(moving->stopped.has_value());
    EXPECT_FALSE(engine.stopped().has_value());
    EXPECT_EQ(moving->definition.alpha[0], 0.9);
    ASSERT_FALSE(moving->log.empty());
    EXPECT_EQ(moving->log.back().change, "restart: restitution.alpha = 0.9 (the world had stopped)");
}

// Compare mode: the second world (B) collapses, alpha = 0.9 for A; both stop (they stay at one time,
// up to the part of one advance) and a live change restarts both, at one time again.
TEST(ExploreCollapse, InCompareModeOneWorldsCollapseStopsBothAndALiveChangeRestartsBoth) {
    Engine engine(collapsing({"restitution.alpha=0.9"}), EngineMode::Threaded);
    engine.post(
        cmd::Compare{collapsing({"restitution.alpha=0.9"}), collapsing(), "compare restitution.alpha 0.3"});
    engine.set_playing(true);
    const auto stopped = wait_for(engine, [](const EngineFrame& f) { return f.stopped.has_value(); });
    ASSERT_TRUE(stopped.has_value()) << "no collapse of B within 30 s";
    EXPECT_EQ(stopped->stopped->reason.rfind("world B: the clock stopped at t = ", 0), 0u)
        << stopped->stopped->reason;
    ASSERT_EQ(stopped->twin.size(), 1u);
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
    const auto still = wait_for(engine, [](const EngineFrame&) { return true; });
    ASSERT_TRUE(still.has_value());
    EXPECT_EQ(still->live.snapshot.time, stopped->live.snapshot.time) << "A went on without B";

    // A may be ahead of B by the part of the last advance (1/60 s of compute) that B did not get to.
    EXPECT_GE(still->live.snapshot.time, still->twin.front().live.snapshot.time);

    // alpha = 0.9 for B as well (A is left as it is): both rebuilt, at one time again.
    const RunFile a = collapsing({"restitution.alpha=0.9"});
    const RunFile b = collapsing({"restitution.alpha=0.9", "gravity=0"});
    engine.post_both(cmd::ApplyLive{live_parameters(resolve(a.world)), a, "gravity = 0"},
                     cmd::ApplyLive{live_parameters(resolve(b.world)), b, "gravity = 0"});
    const auto moving = wait_for(engine, [&](const EngineFrame& f) {
        return f.world_id != stopped->world_id && f.live.snapshot.time > 10.0;
    });
    ASSERT_TRUE(moving.has_value());
    ASSERT_EQ(moving->twin.size(), 1u);
    EXPECT_FALSE(moving->stopped.has_value());
    EXPECT_EQ(moving->twin.front().live.snapshot.time, moving->live.snapshot.time);
    EXPECT_EQ(moving->twin.front().definition.alpha[0], 0.9);
}

// Script mode runs in lockstep: the collapse ends the script with the engine's message and exit 1.
TEST_F(ExploreTest, AScriptFailsAtTheCollapseWithItsMessageAndExitOne) {
    auto e = open(kCollapsing);
    const std::string path = write("collapse.explore", "run 200\n");
    std::ostringstream err;
    EXPECT_EQ(run_script(*e, path, read_script(path), err, nullptr), kExitRunFailed);
    EXPECT_NE(err.str().find("collapse.explore:1: run 200: the clock stopped at t = 4.51"), std::string::npos)
        << err.str();
    EXPECT_NE(err.str().find("inelastic collapse"), std::string::npos) << err.str();
}

// Threaded, through Explorer::apply as the window and the browser use it: play is refused with the
// reason, the frame and the values say stopped, and `set` (any key that changes the world) or
// `restart` brings it back.
TEST_F(ExploreTest, TheThreadedExplorerRefusesPlayWhileStoppedAndASetOrARestartBringsItBack) {
    ExplorerOptions o;
    o.run_path = write("collapse.toml", kCollapsing);
    o.mode = EngineMode::Threaded;
    o.out_dir = dir_.string();
    o.width = 640;
    o.height = 400;
    Explorer e(o);
    std::vector<WorldStop> said;
    e.set_stop_hook([&](const WorldStop& w) { said.push_back(w); });
    auto draw_until = [&](auto ok) {
        const auto until = clock::now() + std::chrono::seconds(30);
        while (clock::now() < until) {
            e.draw_frame();
            if (ok()) return true;
            std::this_thread::sleep_for(std::chrono::milliseconds(10));
        }
        return false;
    };
    ASSERT_TRUE(draw_until([&] { return e.value("stopped") == "true"; })) << "no collapse within 30 s";
    EXPECT_NE(e.value("stopped.reason")->find("inelastic collapse"), std::string::npos);
    EXPECT_EQ(e.value("stopped.time"), e.value("time"));
    ASSERT_EQ(said.size(), 1u);  // the front-end is told once
    try {
        e.apply(act::Play{});
        ADD_FAILURE() << "play was accepted by a stopped world";
    } catch (const ActionError& err) {
        EXPECT_EQ(err.message.rfind("play: the world stopped: the clock stopped at t = ", 0), 0u)
            << err.message;
        EXPECT_NE(err.message.find("set a parameter"), std::string::npos) << err.message;
    }
    // A key that waits for a restart in a running world restarts a stopped one at once (paused here:
    // playing, alpha = 0.3 collapses again within milliseconds).
    e.apply(act::Pause{});
    e.apply(act::Set{"particles.n", "200"});
    EXPECT_EQ(e.value("pending_restart"), "0");
    ASSERT_TRUE(draw_until([&] { return e.value("N") == "200"; }));
    EXPECT_EQ(e.value("stopped"), "false");
    EXPECT_EQ(e.value("time"), "0");
    EXPECT_EQ(e.state().frame.log.back().change, "restart: particles.n = 200 (the world had stopped)");
    EXPECT_NO_THROW(e.apply(act::Play{}));
    ASSERT_TRUE(draw_until([&] { return e.value("stopped") == "true"; })) << "alpha 0.3 collapses again";
    ASSERT_EQ(said.size(), 2u);
    // `restart` brings it back too.
    const auto world = e.state().frame.world_id;
    e.apply(act::Pause{});
    e.apply(act::Restart{});
    ASSERT_TRUE(draw_until([&] { return e.state().frame.world_id != world; }));
    EXPECT_EQ(e.value("stopped"), "false");
    EXPECT_NO_THROW(e.apply(act::Play{}));
    ASSERT_TRUE(draw_until([&] { return e.value("stopped") == "true"; })) << "alpha 0.3 collapses again";
    ASSERT_EQ(said.size(), 3u);
    // A live key (alpha): the world restarts with it and runs on.
    e.apply(act::Set{"restitution.alpha", "0.9"});
    EXPECT_NO_THROW(e.apply(act::Play{}));
    ASSERT_TRUE(draw_until([&] {
        return e.value("stopped") == "false" && std::stod(*e.value("time")) > 20.0;
    })) << "alpha = 0.9 did not run on";
    EXPECT_EQ(e.value("restitution.alpha"), "0.9");
    EXPECT_EQ(e.state().frame.log.back().change, "restart: restitution.alpha = 0.9 (the world had stopped)");
}

}  // namespace
}  // namespace vg::app::explore
