#include "app/explore/window/glfw_window.hpp"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <cstdlib>

namespace vg::app::explore {
namespace {

// GLFW reports errors through a callback; the last one explains a failed call.
std::string& last_error() {
    thread_local std::string e;
    return e;
}

void on_error(int, const char* description) {
    last_error() = description != nullptr ? description : "unknown GLFW error";
}

Window& owner(GLFWwindow* w) {
    return *static_cast<Window*>(glfwGetWindowUserPointer(w));
}

}  // namespace

std::string no_display_reason() {
    const char* x = std::getenv("DISPLAY");
    const char* wl = std::getenv("WAYLAND_DISPLAY");
    if ((x == nullptr || *x == '\0') && (wl == nullptr || *wl == '\0'))
        return "no display (DISPLAY is not set)";
    return "";
}

Window::Window(int width, int height, const std::string& title) {
    if (const std::string why = no_display_reason(); !why.empty()) throw render::RenderUnavailable(why);
    glfwSetErrorCallback(on_error);
    if (glfwInit() != GLFW_TRUE)
        throw render::RenderUnavailable("no window: GLFW could not start (" + last_error() + ")");
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
    glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
    glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
    // The frame has a fixed size (a `size` line changes it, and the window follows).
    glfwWindowHint(GLFW_RESIZABLE, GLFW_FALSE);
    window_ = glfwCreateWindow(width, height, title.c_str(), nullptr, nullptr);
    if (window_ == nullptr) {
        const std::string why = last_error();
        glfwTerminate();
        throw render::RenderUnavailable("no window: " + why);
    }
    glfwSetWindowUserPointer(window_, this);
    glfwSetCursorPosCallback(window_,
                             [](GLFWwindow* w, double x, double y) { owner(w).input_.cursor(x, y); });
    glfwSetCursorEnterCallback(window_, [](GLFWwindow* w, int entered) {
        if (entered == GLFW_FALSE) owner(w).input_.leave();
    });
    glfwSetMouseButtonCallback(window_, [](GLFWwindow* w, int button, int action, int) {
        if (button == GLFW_MOUSE_BUTTON_LEFT) owner(w).input_.button(action == GLFW_PRESS);
    });
    glfwSetScrollCallback(window_, [](GLFWwindow* w, double, double dy) { owner(w).input_.scroll(dy); });
    glfwSetKeyCallback(window_, [](GLFWwindow* w, int key, int, int action, int) {
        if (action == GLFW_PRESS || action == GLFW_REPEAT) owner(w).input_.key(key);
    });
    frame_width_ = width;
    frame_height_ = height;
    set_frame_size(width, height);
    glfwMakeContextCurrent(window_);
    glfwSwapInterval(1);
}

Window::~Window() {
    if (window_ != nullptr) glfwDestroyWindow(window_);
    glfwTerminate();
}

void Window::make_current() {
    glfwMakeContextCurrent(window_);
}

render::GlContext::Proc Window::get_proc_address(const char* name) const {
    return glfwGetProcAddress(name);
}

void Window::poll(double seconds) {
    if (seconds > 0)
        glfwWaitEventsTimeout(seconds);
    else
        glfwPollEvents();
}

bool Window::close_requested() const {
    return glfwWindowShouldClose(window_) == GLFW_TRUE;
}

void Window::swap() {
    glfwSwapBuffers(window_);
}

std::pair<int, int> Window::framebuffer_size() const {
    int w = 0, h = 0;
    glfwGetFramebufferSize(window_, &w, &h);
    return {w, h};
}

void Window::set_frame_size(int width, int height) {
    if (width != frame_width_ || height != frame_height_) glfwSetWindowSize(window_, width, height);
    frame_width_ = width;
    frame_height_ = height;
    int ww = 0, wh = 0;
    glfwGetWindowSize(window_, &ww, &wh);
    input_.set_scale(ww, wh, width, height);
}

}  // namespace vg::app::explore
