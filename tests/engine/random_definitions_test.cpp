// Robustness over the whole space of definitions (issue: "never a crash, a hang or a NaN run").
// Random definitions, sensible and extreme mixed, with a few impossible values: each is refused by
// check() with a parameter name, or refused by the World with std::invalid_argument (a start that
// cannot be placed), or it builds and runs with the full validation every few events. A run may
// end only with the documented EngineError of an inelastic collapse (the dynamics of very
// inelastic, dense or gravity-bound gases); an overlap, a disk outside its cell, a non-finite value
// or any other exception is a bug. A longer campaign of this kind (about 10^4 definitions under
// ASan/UBSan) found the periodic-side rounding loop that world_test.cpp now pins.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <stdexcept>
#include <string>

#include "engine/world.hpp"
#include "tests/support/random_worlds.hpp"

TEST(RandomDefinitions, AreRefusedByNameOrRunValidatedUntilTheEndOrAnInelasticCollapse) {
    // VIBROGAS_RANDOM_DEFINITIONS=K draws K definitions (a longer campaign) instead of 300.
    const char* env = std::getenv("VIBROGAS_RANDOM_DEFINITIONS");
    const std::uint64_t cases = env ? std::strtoull(env, nullptr, 10) : 300;
    int refused = 0, ran = 0, collapsed = 0;
    for (std::uint64_t c = 0; c < cases; ++c) {
        const vg::WorldDef def = vg::testing::random_definition(1000 + c);
        if (const auto err = vg::check(def)) {
            EXPECT_FALSE(err->parameter.empty()) << "case " << c << ": " << err->message;
            EXPECT_FALSE(err->message.empty()) << "case " << c;
            ++refused;
            continue;
        }
        try {
            vg::World w(def);
            w.advance_events(4000);
            EXPECT_TRUE(std::isfinite(w.kinetic_energy())) << "case " << c;
            w.validate();
            ++ran;
        } catch (const std::invalid_argument& e) {
            EXPECT_NE(std::string(e.what()).find("eta0"), std::string::npos)
                << "case " << c << ": " << e.what();
            ++refused;
        } catch (const vg::EngineError& e) {
            const std::string what = e.what();
            EXPECT_NE(what.find("inelastic collapse"), std::string::npos) << "case " << c << ": " << what;
            EXPECT_EQ(what.find("validation failed"), std::string::npos) << "case " << c << ": " << what;
            ++collapsed;
        }
    }
    std::printf("random definitions: %d refused, %d ran, %d ended in an inelastic collapse\n", refused, ran,
                collapsed);
    EXPECT_GT(ran, static_cast<int>(cases / 3));  // the draw must exercise the engine, not only the checks
}
