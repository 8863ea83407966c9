// The window's input (app/explore/window/window_input.hpp): GLFW's events become the explorer's
// input events in frame pixels, in order, one UI frame each, with a click's press and release kept
// apart and runs of pointer moves merged. No display needed.
#include <gtest/gtest.h>

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include "app/explore/ui_panel.hpp"
#include "app/explore/window/window_input.hpp"

namespace vg::app::explore {
namespace {

TEST(WindowInput, AClickIsAMoveAPressAndAReleaseEachItsOwnFrameInFramePixels) {
    WindowInput in;
    in.set_scale(640, 360, 1280, 720);  // a HiDPI window: 2 frame pixels per screen coordinate
    in.cursor(100.0, 50.0);
    in.button(true);
    in.button(false);
    const Explorer::InputEvent move = in.pop(), press = in.pop(), release = in.pop();
    EXPECT_TRUE(in.empty());
    EXPECT_FLOAT_EQ(move.x, 200.0f);
    EXPECT_FLOAT_EQ(move.y, 100.0f);
    EXPECT_FALSE(move.down);
    EXPECT_TRUE(press.down);
    EXPECT_FLOAT_EQ(press.x, 200.0f);
    EXPECT_FALSE(release.down);
}

TEST(WindowInput, PointerMovesMergeIntoTheNewestButNotAcrossAPress) {
    WindowInput in;
    in.set_scale(100, 100, 100, 100);
    for (int k = 0; k < 50; ++k) in.cursor(k, k);
    in.button(true);
    in.cursor(60, 61);  // a drag
    in.cursor(70, 71);
    const Explorer::InputEvent moved = in.pop(), press = in.pop(), drag = in.pop();
    EXPECT_TRUE(in.empty());
    EXPECT_FLOAT_EQ(moved.x, 49.0f);
    EXPECT_TRUE(press.down);
    EXPECT_FLOAT_EQ(press.x, 49.0f);
    EXPECT_TRUE(drag.down);
    EXPECT_FLOAT_EQ(drag.x, 70.0f);
    EXPECT_FLOAT_EQ(drag.y, 71.0f);
}

TEST(WindowInput, KeysAndTheWheelLastOneFrameAndUnknownKeysAreIgnored) {
    WindowInput in;
    in.key(GLFW_KEY_SPACE);
    in.key(GLFW_KEY_F11);  // not one of the explorer's keys
    in.scroll(-1.0);
    const Explorer::InputEvent space = in.pop(), after_key = in.pop(), wheel = in.pop(),
                               after_wheel = in.pop();
    EXPECT_TRUE(in.empty());
    EXPECT_EQ(space.key, key_index("space"));
    EXPECT_EQ(after_key.key, -1);
    EXPECT_FLOAT_EQ(wheel.wheel, -1.0f);
    EXPECT_FLOAT_EQ(after_wheel.wheel, 0.0f);
}

TEST(WindowInput, GlfwKeysMapToTheScriptsKeyNames) {
    EXPECT_EQ(key_name_of_glfw(GLFW_KEY_P), "p");
    EXPECT_EQ(key_name_of_glfw(GLFW_KEY_7), "7");
    EXPECT_EQ(key_name_of_glfw(GLFW_KEY_ESCAPE), "escape");
    EXPECT_EQ(key_name_of_glfw(GLFW_KEY_KP_ENTER), "enter");
    EXPECT_EQ(key_name_of_glfw(GLFW_KEY_F1), "");
    for (int k = GLFW_KEY_A; k <= GLFW_KEY_Z; ++k) EXPECT_GE(key_index(key_name_of_glfw(k)), 0) << k;
}

}  // namespace
}  // namespace vg::app::explore
