// Script lines and Actions: each verb parses into its Action and back into the same line; a bad
// line says what is wrong.
#include <gtest/gtest.h>

#include "app/explore/action.hpp"

namespace vg::app::explore {
namespace {

TEST(ExploreAction, EachVerbReadsBackIntoTheLineItCameFrom) {
    for (const char* line : {"size 800x600",
                             "set restitution.alpha 0.7",
                             "restart",
                             "run 10",
                             "pause",
                             "play",
                             "step collision",
                             "step event",
                             "step 0.5",
                             "speed 20",
                             "speed max",
                             "color temperature",
                             "color-species big",
                             "color-species auto",
                             "arrows on",
                             "trail 8",
                             "plot T off",
                             "reset-averages",
                             "panel closed",
                             "click 1.5 2",
                             "click-pixel 10 20",
                             "key space",
                             "select 4",
                             "select none",
                             "screenshot a",
                             "record start m.mp4",
                             "record stop",
                             "save-runfile x.toml",
                             "compare restitution.alpha 0.7",
                             "expect time >= 3"}) {
        const auto a = parse_action(line);
        ASSERT_TRUE(a.has_value()) << line;
        EXPECT_EQ(to_line(*a), line);
    }
}

TEST(ExploreAction, CommentsAndBlankLinesAreNoAction) {
    EXPECT_FALSE(parse_action("").has_value());
    EXPECT_FALSE(parse_action("   # run 10").has_value());
    EXPECT_EQ(to_line(*parse_action("run 10  # ten")), "run 10");
}

TEST(ExploreAction, ABadLineSaysWhatIsWrong) {
    auto message = [](const char* line) {
        try {
            parse_action(line);
        } catch (const ActionError& e) {
            return e.message;
        }
        return std::string("(accepted)");
    };
    EXPECT_EQ(message("jump"), std::string("unknown verb 'jump' (the verbs: ") + kVerbs + ")");
    EXPECT_EQ(message("run ten"), "the time of 'run' must be a number, got 'ten'");
    EXPECT_EQ(message("size 800"), "size must be WIDTHxHEIGHT, e.g. 1280x720, got '800'");
    EXPECT_EQ(message("arrows maybe"), "arrows must be on or off, got 'maybe'");
    EXPECT_EQ(message("record"), "'record' takes start FILE or stop");
}

}  // namespace
}  // namespace vg::app::explore
