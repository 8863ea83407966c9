#pragma once
// The explorer: the ExplorerState, the Engine and the renderer wired together. apply() carries
// out an Action (from a widget, a script line or, later, the HTTP API); draw_frame() draws one
// UI frame (the scene, then the panel's widgets, in one Dear ImGui frame) into an image, feeding
// ImGui the input queued by the front-end, and applies the Actions the widgets returned.
// A front-end only queues input (click_pixel, key, ...) and shows image().

#include <chrono>
#include <deque>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "app/explore/action.hpp"
#include "app/explore/engine_thread.hpp"
#include "app/explore/explorer_state.hpp"
#include "render/draw/renderer.hpp"
#include "render/gl/gl_context.hpp"
#include "render/output/image.hpp"

namespace vg::render {
class MovieSink;
}

namespace vg::app::explore {

struct ExplorerOptions {
    std::string run_path;
    std::vector<std::string> set;  // --set key=value overrides of the run file, before any change
    EngineMode mode = EngineMode::Lockstep;
    std::string out_dir = ".";  // screenshots, movies, saved run files (relative names)
    int width = 1280, height = 720;
    double frame_dt = 0.5;      // lockstep: simulated time between UI frames during `run`
    int samples_per_frame = 4;  // observable samples per UI frame (lockstep)
    std::string backend = "osmesa";
};

// A failed `expect`: exit 1, naming the line.
struct ExpectFailed {
    std::string message;
};

class Explorer {
  public:
    explicit Explorer(const ExplorerOptions& options);  // throws UsageError
    // The same, drawing with `context` (a window's) instead of options.backend's offscreen one.
    Explorer(const ExplorerOptions& options, std::unique_ptr<render::GlContext> context);
    ~Explorer();

    // Throws ActionError for an action it cannot run, ExpectFailed for a failed expect.
    void apply(const Action& a);
    void draw_frame();
    // Draws frames until every queued input event has reached ImGui.
    void settle();

    // One input state for ImGui, as a front-end (the browser's) delivers it: the pointer at frame
    // pixel (x, y) (negative: outside), the left button, a key held (key_index(), -1: none) and
    // the wheel's turn; the right and middle buttons, Ctrl and Shift held, and the text the key
    // typed (UTF-8, for ImGui's text fields: a slider Ctrl+clicked into a number field). Each
    // queued event is one UI frame's input.
    struct InputEvent {
        float x = -1, y = -1;
        bool down = false;
        int key = -1;
        float wheel = 0;
        bool right = false, middle = false;
        bool ctrl = false, shift = false;
        std::string text{};
    };
    void queue_input(const InputEvent& e) { input_.push_back(e); }
    bool input_pending() const { return !input_.empty(); }

    // Called when a frame first shows a stopped world (an inelastic collapse...): a front-end says so.
    void set_stop_hook(std::function<void(const WorldStop&)> hook) { stop_hook_ = std::move(hook); }
    // Called after every UI frame is drawn (a window shows it then), before the frame's actions run.
    void set_frame_hook(std::function<void()> hook) { frame_hook_ = std::move(hook); }
    // Copies the last frame into the context's own framebuffer of width x height pixels (a window's
    // back buffer), and reads that buffer back: what a window shows, drawn by nothing else.
    void present(int width, int height) const { renderer_->present(width, height); }
    static void read_presented(int width, int height, render::Image& out) {
        render::Renderer::read_presented(width, height, out);
    }

    const render::Image& image() const { return image_; }
    // The renderer, for where the last frame put the box (box_layout, view_layout).
    const render::Renderer& renderer() const { return *renderer_; }
    const ExplorerState& state() const { return state_; }
    Engine& engine() { return *engine_; }
    // A value of the state by name, as `expect` reads it (nothing for an unknown key).
    std::optional<std::string> value(const std::string& key) const;

  private:
    using InputFrame = InputEvent;
    void new_renderer(int width, int height);
    void take_engine_frame();
    void set(const act::Set& s);
    void post_to_both(EngineCommand first, std::optional<EngineCommand> second);  // second: compare mode's
    void compare(const act::Compare& c);
    render::BoxView box_view() const;
    void set_view(double zoom, double x, double y);
    void run_for(double t);
    void queue_click(float x, float y);
    std::string output_path(const std::string& name) const;
    void stop_recording();

    ExplorerOptions options_;
    ExplorerState state_;
    std::unique_ptr<Engine> engine_;
    std::unique_ptr<render::GlContext> context_;
    std::unique_ptr<render::Renderer> renderer_;
    render::Image image_;
    bool styled_ = false;
    std::deque<InputFrame> input_;
    float mouse_x_ = -1, mouse_y_ = -1;
    InputEvent held_;  // the buttons and modifiers of the last input event
    std::unique_ptr<render::MovieSink> movie_;
    std::string movie_path_;
    std::function<void()> frame_hook_;
    std::function<void(const WorldStop&)> stop_hook_;
    bool view_changed_ = false;
    std::chrono::steady_clock::time_point last_box_draw_{};  // large boxes: when last drawn, and how long
    std::chrono::steady_clock::duration
        last_box_duration_{};  // zoom or pan changed since the last frame was drawn
};

}  // namespace vg::app::explore
