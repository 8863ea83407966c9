// Enum names from one table per enum (engine/enum_names.hpp): read both ways, the first name of a
// value is the written one, later ones are aliases.
#include "engine/enum_names.hpp"

#include <gtest/gtest.h>

#include "app/run/manifest.hpp"
#include "engine/wall_kind_names.hpp"

namespace {

enum class Shape { Disk, Square, Unlisted };
constexpr vg::Choice<Shape> kShapes[] = {
    {"disk", Shape::Disk}, {"square", Shape::Square}, {"box", Shape::Square}};

}  // namespace

TEST(EnumNames, ATableReadsBothWays) {
    EXPECT_STREQ(vg::name_of(kShapes, Shape::Disk), "disk");
    EXPECT_STREQ(vg::name_of(kShapes, Shape::Square), "square");  // the first name, not the alias
    EXPECT_EQ(vg::value_of(kShapes, "box"), Shape::Square);
    EXPECT_EQ(vg::value_of(kShapes, "circle"), std::nullopt);
    EXPECT_STREQ(vg::name_of(kShapes, Shape::Unlisted), "?");  // a value missing from its table
    EXPECT_TRUE(vg::is_primary(kShapes, kShapes[1]));
    EXPECT_FALSE(vg::is_primary(kShapes, kShapes[2]));
}

// Messages list the written names only, in table order.
TEST(EnumNames, ListNamesSkipsAliases) {
    EXPECT_EQ(vg::list_names(kShapes), "disk or square");
    EXPECT_EQ(vg::list_names(kShapes, ", "), "disk, square");
}

// Every wall kind has a name, and "vibrating" reads as the sawtooth wall.
TEST(EnumNames, EveryWallKindIsNamed) {
    for (auto k : {vg::WallKind::Periodic, vg::WallKind::Elastic, vg::WallKind::Sawtooth,
                   vg::WallKind::Thermal, vg::WallKind::Sinusoidal})
        EXPECT_STRNE(vg::name_of(vg::kWallKindNames, k), "?");
    EXPECT_STREQ(vg::name_of(vg::kWallKindNames, vg::WallKind::Sawtooth), "sawtooth");
    EXPECT_EQ(vg::value_of(vg::kWallKindNames, "vibrating"), vg::WallKind::Sawtooth);
}

// run.json's steady_state.reason: the names scripts read.
TEST(EnumNames, AveragingStartNamesAreTheManifests) {
    EXPECT_STREQ(vg::app::to_string(vg::app::AveragingStart::Steady), "steady");
    EXPECT_STREQ(vg::app::to_string(vg::app::AveragingStart::MaxTime), "max_time");
    EXPECT_STREQ(vg::app::to_string(vg::app::AveragingStart::Interrupted), "interrupted");
}
