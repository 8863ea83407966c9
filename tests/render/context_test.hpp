#pragma once
// The fixture of renderer tests that draw: an activated OSMesa context, or the test skipped with
// the reason none could be made (apart from render_fixture.hpp, which the benchmarks include too).

#include <gtest/gtest.h>

#include <memory>
#include <string>

#include "render_fixture.hpp"

namespace vg::render::testing {

class ContextTest : public ::testing::Test {
protected:
    void SetUp() override {
        context_ = try_context(why_);
        if (!context_) GTEST_SKIP() << why_;
    }
    std::unique_ptr<GlContext> context_;
    std::string why_;
};

}  // namespace vg::render::testing
