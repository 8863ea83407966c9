// Axis ticks and labels of the plot widget.
#include <gtest/gtest.h>

#include "render/plot.hpp"

namespace vg::render {
namespace {

TEST(AxisTicks, LinearTicksAreNiceStepsInsideTheRange) {
    EXPECT_EQ(axis_ticks(0.0, 1.0, AxisScale::Linear, 5), (std::vector<double>{0, 0.2, 0.4, 0.6000000000000001, 0.8, 1.0}));
    const auto t = axis_ticks(-3.7, 12.2, AxisScale::Linear, 4);
    ASSERT_FALSE(t.empty());
    EXPECT_GE(t.front(), -3.7);
    EXPECT_LE(t.back(), 12.2);
    EXPECT_NEAR(t[1] - t[0], 5.0, 1e-12);
}

TEST(AxisTicks, LogTicksAreDecadesAndSubdivideShortRanges) {
    EXPECT_EQ(axis_ticks(1e-4, 1.0, AxisScale::Log, 5), (std::vector<double>{1e-4, 1e-3, 1e-2, 1e-1, 1.0}));
    const auto t = axis_ticks(0.1, 10.0, AxisScale::Log, 5);
    EXPECT_EQ(t.size(), 7u);  // 0.1 0.2 0.5 1 2 5 10
    EXPECT_TRUE(axis_ticks(-1.0, 10.0, AxisScale::Log).empty());
}

TEST(TickLabel, ShortAndReadable) {
    EXPECT_EQ(tick_label(0.0), "0");
    EXPECT_EQ(tick_label(0.5), "0.5");
    EXPECT_EQ(tick_label(1e-4), "1e-4");
    EXPECT_EQ(tick_label(20000), "2e4");
    EXPECT_EQ(tick_label(-2.5), "-2.5");
}

}  // namespace
}  // namespace vg::render
