#pragma once
// The window's input, turned into the explorer's input events: GLFW's callbacks (cursor, left
// button, wheel, keys) arrive here in window coordinates and leave as Explorer::InputEvents in
// frame pixels, one ImGui frame each, in the order they happened. A press and its release within
// one frame stay two events, so no click is lost to a slow frame; runs of pure pointer moves are
// merged into the newest, so a fast mouse does not queue a backlog of frames.
// No GLFW calls here (only its key codes), so it is tested without a display.

#include <deque>
#include <string>

#include "app/explore/explorer.hpp"

namespace vg::app::explore {

class WindowInput {
  public:
    // Window size in screen coordinates and the frame's size in pixels (they differ on a HiDPI
    // screen, or when the window manager resized the window).
    void set_scale(int window_width, int window_height, int frame_width, int frame_height);

    void cursor(double x, double y);  // window coordinates
    void button(bool down);           // the left button
    void scroll(double dy);           // wheel turns, positive away from the user
    void key(int glfw_key);           // a key pressed (GLFW_KEY_*); unknown keys are ignored
    void leave();                     // the pointer left the window

    bool empty() const { return queue_.empty(); }
    // The oldest event, for the next UI frame.
    Explorer::InputEvent pop();

  private:
    void push(Explorer::InputEvent e, bool mergeable);
    Explorer::InputEvent pointer_;  // where the pointer is and whether the button is held
    double sx_ = 1.0, sy_ = 1.0;
    std::deque<Explorer::InputEvent> queue_;
    bool last_mergeable_ = false;
};

// The explorer's name (`key NAME`) of a GLFW key code, or "" for a key the explorer does not take.
std::string key_name_of_glfw(int glfw_key);

}  // namespace vg::app::explore
