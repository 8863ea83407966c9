#include "app/explore/window/window_input.hpp"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include "app/explore/ui_panel.hpp"

namespace vg::app::explore {

void WindowInput::set_scale(int window_width, int window_height, int frame_width, int frame_height) {
    sx_ = window_width > 0 ? static_cast<double>(frame_width) / window_width : 1.0;
    sy_ = window_height > 0 ? static_cast<double>(frame_height) / window_height : 1.0;
}

void WindowInput::push(Explorer::InputEvent e, bool mergeable) {
    if (mergeable && last_mergeable_ && !queue_.empty())
        queue_.back() = e;
    else
        queue_.push_back(e);
    last_mergeable_ = mergeable;
}

void WindowInput::cursor(double x, double y) {
    pointer_.x = static_cast<float>(x * sx_);
    pointer_.y = static_cast<float>(y * sy_);
    push(pointer_, true);
}

void WindowInput::button(bool down) {
    pointer_.down = down;
    push(pointer_, false);
}

void WindowInput::scroll(double dy) {
    Explorer::InputEvent e = pointer_;
    e.wheel = static_cast<float>(dy);
    push(e, false);
    push(pointer_, false);  // the wheel's turn is one frame's
}

void WindowInput::key(int glfw_key) {
    const int k = key_index(key_name_of_glfw(glfw_key));
    if (k < 0) return;
    Explorer::InputEvent e = pointer_;
    e.key = k;
    push(e, false);
    push(pointer_, false);  // held for one frame, then released
}

void WindowInput::leave() {
    pointer_.x = pointer_.y = -1;
    push(pointer_, true);
}

Explorer::InputEvent WindowInput::pop() {
    Explorer::InputEvent e = queue_.front();
    queue_.pop_front();
    if (queue_.empty()) last_mergeable_ = false;
    return e;
}

std::string key_name_of_glfw(int k) {
    if (k >= GLFW_KEY_A && k <= GLFW_KEY_Z) return std::string(1, static_cast<char>('a' + (k - GLFW_KEY_A)));
    if (k >= GLFW_KEY_0 && k <= GLFW_KEY_9) return std::string(1, static_cast<char>('0' + (k - GLFW_KEY_0)));
    switch (k) {
        case GLFW_KEY_SPACE:
            return "space";
        case GLFW_KEY_ESCAPE:
            return "escape";
        case GLFW_KEY_ENTER:
        case GLFW_KEY_KP_ENTER:
            return "enter";
        case GLFW_KEY_TAB:
            return "tab";
        case GLFW_KEY_BACKSPACE:
            return "backspace";
        case GLFW_KEY_LEFT:
            return "left";
        case GLFW_KEY_RIGHT:
            return "right";
        case GLFW_KEY_UP:
            return "up";
        case GLFW_KEY_DOWN:
            return "down";
        default:
            return "";
    }
}

}  // namespace vg::app::explore
