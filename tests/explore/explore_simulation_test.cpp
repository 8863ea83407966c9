// The explorer's engine side (Simulation): parameter changes mid-run, each followed by a full
// validation of the world, with the energy account E(t) - E(0) = injected + driven - dissipated +
// (potential energy a gravity change gives) consistent across every change.
#include <gtest/gtest.h>

#include <cmath>

#include "app/explore/simulation.hpp"
#include "app/run_file.hpp"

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
