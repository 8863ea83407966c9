#pragma once
// The explorer's window: a GLFW window whose GL 3.3 core context is the one the renderer draws
// with (a render::GlContext, like OSMesa's). The renderer still draws into its own framebuffer;
// the window only gets that picture copied into its back buffer (Renderer::present) and sends its
// mouse and keys to a WindowInput. One window per process (GLFW is initialised with it).

#include <string>
#include <utility>

#include "app/explore/window/window_input.hpp"
#include "render/gl/gl_context.hpp"

struct GLFWwindow;

namespace vg::app::explore {

class Window : public render::GlContext {
  public:
    // Opens a width x height window titled `title`. Throws render::RenderUnavailable when no window
    // can open (no DISPLAY, no X server, no GL 3.3), saying why.
    Window(int width, int height, const std::string& title);
    ~Window() override;
    Window(const Window&) = delete;
    Window& operator=(const Window&) = delete;

    void make_current() override;
    Proc get_proc_address(const char* name) const override;
    std::string backend() const override { return "GLFW window"; }

    // Handles the window system's events (input goes to input()), waiting at most `seconds`.
    void poll(double seconds = 0.0);
    bool close_requested() const;
    void swap();
    // The back buffer's size in pixels (what present() fills).
    std::pair<int, int> framebuffer_size() const;
    // The frame's size, for the input's scale from window coordinates to frame pixels.
    void set_frame_size(int width, int height);
    WindowInput& input() { return input_; }

  private:
    GLFWwindow* window_ = nullptr;
    WindowInput input_;
    int frame_width_ = 0, frame_height_ = 0;
};

// Why no window can open here, or "" when one may: DISPLAY (or WAYLAND_DISPLAY) unset.
std::string no_display_reason();

}  // namespace vg::app::explore
