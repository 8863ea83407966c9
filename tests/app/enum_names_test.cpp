// Enum names from one table per enum (app/enum_names.hpp): read both ways, the first name of a
// value is the written one, later ones are aliases.
#include "app/enum_names.hpp"

#include <gtest/gtest.h>

#include "app/run/manifest.hpp"

namespace {

enum class Shape { Disk, Square, Unlisted };
constexpr vg::app::Choice<Shape> kShapes[] = {
    {"disk", Shape::Disk}, {"square", Shape::Square}, {"box", Shape::Square}};

}  // namespace

TEST(EnumNames, ATableReadsBothWays) {
    EXPECT_STREQ(vg::app::name_of(kShapes, Shape::Disk), "disk");
    EXPECT_STREQ(vg::app::name_of(kShapes, Shape::Square), "square");  // the first name, not the alias
    EXPECT_EQ(vg::app::value_of(kShapes, "box"), Shape::Square);
    EXPECT_EQ(vg::app::value_of(kShapes, "circle"), std::nullopt);
    EXPECT_STREQ(vg::app::name_of(kShapes, Shape::Unlisted), "?");  // a value missing from its table
    EXPECT_TRUE(vg::app::is_primary(kShapes, kShapes[1]));
    EXPECT_FALSE(vg::app::is_primary(kShapes, kShapes[2]));
}

// run.json's steady_state.reason: the names scripts read.
TEST(EnumNames, AveragingStartNamesAreTheManifests) {
    EXPECT_STREQ(vg::app::to_string(vg::app::AveragingStart::Steady), "steady");
    EXPECT_STREQ(vg::app::to_string(vg::app::AveragingStart::MaxTime), "max_time");
    EXPECT_STREQ(vg::app::to_string(vg::app::AveragingStart::Interrupted), "interrupted");
}
