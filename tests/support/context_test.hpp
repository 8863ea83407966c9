#pragma once
// The fixture of renderer tests that draw: an activated OSMesa context, or the test skipped with
// the reason none could be made (failed where the renderer is required) (apart from render_fixture.hpp, which
// the benchmarks include too).

#include <gtest/gtest.h>

#include <cstdint>
#include <cstdlib>
#include <memory>
#include <string>

#include "render/draw/colourmap.hpp"
#include "tests/support/render_fixture.hpp"

namespace vg::testing {

// VIBROGAS_REQUIRE_RENDER=1 (scripts/test.sh sets it) makes a missing OSMesa a failure, so a
// machine without it cannot pass the suite by skipping every drawing test.
inline bool render_required() {
    const char* v = std::getenv("VIBROGAS_REQUIRE_RENDER");
    return v != nullptr && std::string(v) == "1";
}

// Whether the pixel at p is colour c within `tol` per channel (anti-aliasing, colour rounding).
inline bool is_colour(const std::uint8_t* p, render::Rgba8 c, int tol = 3) {
    return std::abs(p[0] - c.r) <= tol && std::abs(p[1] - c.g) <= tol && std::abs(p[2] - c.b) <= tol;
}

class ContextTest : public ::testing::Test {
  protected:
    void SetUp() override {
        context_ = try_context(why_);
        if (!context_ && render_required()) FAIL() << why_ << " (VIBROGAS_REQUIRE_RENDER=1)";
        if (!context_) GTEST_SKIP() << why_;
    }
    std::unique_ptr<render::GlContext> context_;
    std::string why_;
};

}  // namespace vg::testing
