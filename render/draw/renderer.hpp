#pragma once
// The renderer: one frame = header (one line, or more in a narrow frame), the box (walls by kind, disks
// coloured by a mode, optional arrows and trails), a colour bar, and plots beside the box sharing its y axis.
// Draws into its own framebuffer and reads the picture back into an Image.
//
//   auto context = vg::render::create_osmesa_context();   // throws RenderUnavailable
//   vg::render::activate(*context);
//   vg::render::Renderer renderer(options);
//   renderer.render(snapshot, info, panels, image);

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "engine/snapshot.hpp"
#include "render/draw/colour_modes.hpp"
#include "render/draw/frame_layout.hpp"
#include "render/draw/layout.hpp"
#include "render/draw/plot.hpp"
#include "render/output/image.hpp"

struct ImGuiIO;  // Dear ImGui's input and settings (imgui.h)

namespace vg::render {

// A zoomed view of the box: `zoom` times the box's scale (1 = the whole box), centred on the point
// at fractions (cx, cy) of the box's width and drawn height (0.5, 0.5 = its middle); the view is
// kept inside the box.
struct BoxView {
    double zoom = 1.0;
    double cx = 0.5, cy = 0.5;
};

struct RendererOptions {
    int width = 1280, height = 720;  // frame size in pixels
    ColourMode colour = ColourMode::Species;
    ColourRange range;                     // fixed colour range (unset = from each frame's data)
    std::optional<ColourmapId> colourmap;  // in place of the colour mode's own map (continuous modes)
    // The species ColourMode::SpeciesTemperature colours (index; unset = the lightest).
    std::optional<std::size_t> colour_species;
    bool arrows = false;  // velocity arrows
    int trail = 0;        // number of past frames joined into trails (0 = none)
    bool header = true;   // header line with time, collisions, rate and parameters
    bool colour_bar = true;
    // Pixels on the right of the frame left free for an interactive panel (the explorer's): the
    // header, box, colour bar and plots are laid out in the width that remains.
    int panel_width = 0;
    // Boxes side by side (2: the explorer's compare mode, render_pair): each gets its share of the
    // box's room, and the plots follow the last one.
    int boxes = 1;
    BoxView view;            // zoom and pan of the box (the profiles follow its heights)
    bool cache_box = false;  // keep a copy of each frame's box pass for UiPass::reuse_box
};

// An interactive pass in the frame's Dear ImGui frame (the explorer's controls): `input` is called
// before the frame starts (mouse, keys, characters go into the io), `widgets` inside it, after the
// scene's own drawing, so widgets are drawn on top of the picture. Either may be empty.
struct UiPass {
    std::function<void(ImGuiIO&)> input;
    std::function<void()> widgets;
    // Draw the box as in the last frame (a copy of its pixels) instead of drawing the snapshot
    // again: a UI that must answer quickly with a box too large to redraw every frame (10^5 disks).
    // Honoured only when options().cache_box is on and nothing that changes the box's picture (size,
    // layout, colours, view) changed since; otherwise the box is drawn.
    bool reuse_box = false;
};

// The header line's content that a snapshot does not hold.
struct FrameInfo {
    // A wall-clock rate is never drawn: it made two renders of one run differ (kept so callers
    // that set it still compile).
    double collisions_per_second = -1.0;
    std::string parameters;  // key parameters, e.g. "N=500 eta0=0.04 alpha=0.9", fields 3 spaces apart
    // Pair collisions per disk per unit of simulated time (each collision counts for both disks),
    // measured by the caller from simulated time only; < 0 = not shown.
    double collision_frequency = -1.0;
    std::string time_unit;  // e.g. "sigma/v0"; empty = none shown
    // Captions under the boxes in place of their size (compare mode: what differs); empty = the size.
    std::vector<std::string> box_captions;
};

// Smallest and largest frame sizes accepted (the renderer's framebuffer limit is larger).
inline constexpr int kMinFrameSide = 64;
inline constexpr int kMaxFrameSide = 8192;

class Renderer {
  public:
    // Requires a current GL context on which activate() succeeded. Throws std::invalid_argument for
    // a size outside [kMinFrameSide, kMaxFrameSide].
    explicit Renderer(const RendererOptions& options);
    ~Renderer();
    Renderer(const Renderer&) = delete;
    Renderer& operator=(const Renderer&) = delete;

    void render(const Snapshot& s, const FrameInfo& info, const PlotPanels& plots, Image& out);
    // The same with an interactive pass (see UiPass).
    void render(const Snapshot& s, const FrameInfo& info, const PlotPanels& plots, Image& out,
                const UiPass& ui);

    // Two boxes side by side (options().boxes must be 2), e.g. two worlds that differ in one
    // parameter; `plots` are drawn once, beside the second box (overlay the two worlds' series).
    // The second box is coloured on the first one's colour scale, so equal colours mean equal values.
    void render_pair(const Snapshot& a, const Snapshot& b, const FrameInfo& info, const PlotPanels& plots,
                     Image& out, const UiPass& ui);
    // Where the second box was drawn in the last render_pair frame.
    const BoxLayout& second_box_layout() const { return box2_; }

    // Shows the last frame in the context's own framebuffer (a window's back buffer, which the
    // caller then swaps), scaled to width x height pixels. No drawing: a copy of the frame's pixels.
    void present(int width, int height) const;
    // The window's back buffer as present() left it (width x height), row 0 at the top.
    static void read_presented(int width, int height, Image& out);

    // Changes what is drawn from the next frame on (colour mode, arrows, panel width...). The frame
    // size is fixed at construction: throws std::invalid_argument when `options` has another one.
    void set_options(const RendererOptions& options);

    // Where the box was drawn in the last frame (its frame on the picture).
    const BoxLayout& box_layout() const { return box_; }
    // Where everything went in the last frame (box, colour bar, panels, text size).
    const FrameLayout& frame_layout() const { return frame_; }
    // How box points map to pixels in the last frame: box_layout() unless zoomed (then the same
    // frame shows the part of the box in view, at the zoomed scale).
    const BoxLayout& view_layout() const { return view_; }
    const ColourScale& colour_scale() const { return scale_; }
    const RendererOptions& options() const { return options_; }
    // What each plot panel of the last frame drew (legend entries...), in the order of
    // PlotPanels::profiles and ::others; panels that did not fit the frame are missing.
    const std::vector<PlotDrawn>& profiles_drawn() const { return profiles_drawn_; }
    const std::vector<PlotDrawn>& others_drawn() const { return others_drawn_; }
    // The tick labels of the box's own axes in the last frame (width under it, height left of it).
    const std::vector<std::string>& box_x_ticks() const { return box_x_ticks_; }
    const std::vector<std::string>& box_y_ticks() const { return box_y_ticks_; }
    // Where those labels were drawn, in the same order.
    const std::vector<PixelRect>& box_x_tick_boxes() const { return box_x_tick_boxes_; }
    const std::vector<PixelRect>& box_y_tick_boxes() const { return box_y_tick_boxes_; }
    // The lines of the captions shared by a group of panels (what they average over), as drawn.
    const std::vector<PixelRect>& captions_drawn() const { return captions_drawn_; }

  private:
    // The stages of render(): header lines and box layout; the GL pass of the box (background,
    // walls, disks, arrows, trails); the ImGui pass of text, colour bar and plots around it.
    std::vector<std::string> lay_out(const Snapshot& s, const FrameInfo& info, const PlotPanels& plots);
    void draw_box(const Snapshot& s, const Snapshot* second);
    void draw_overlay(const Snapshot& s, const Snapshot* second, const FrameInfo& info,
                      const std::vector<std::string>& header, const PlotPanels& plots, const UiPass& pass);
    void render_frame(const Snapshot& s, const Snapshot* second, const FrameInfo& info,
                      const PlotPanels& plots, Image& out, const UiPass& pass);

    struct Impl;
    std::unique_ptr<Impl> impl_;
    RendererOptions options_;
    int header_lines_ = 1;        // most lines of any header so far
    int caption_rows_ = 0;        // rows above the profiles kept for their caption (0..2)
    int other_caption_rows_ = 0;  // rows above a row of distributions kept for their caption (0..1)
    bool box_cached_ = false;     // the cache holds the last box pass, drawn with cached_options_
    RendererOptions cached_options_;
    BoxLayout cached_box_;
    FrameLayout frame_;       // the last frame's layout
    BoxLayout box_, box2_;    // the boxes' frames on the picture
    BoxLayout view_, view2_;  // their zoomed views (the same unless zoomed)
    ColourScale scale_;
    std::vector<PlotDrawn> profiles_drawn_, others_drawn_;
    std::vector<std::string> box_x_ticks_, box_y_ticks_;
    std::vector<PixelRect> box_x_tick_boxes_, box_y_tick_boxes_, captions_drawn_;
};

// The view of `frame` (a box's place in the picture) that `view` shows: the same pixels, a part of
// the box at zoom times the scale, kept inside the box.
BoxLayout zoomed_layout(const BoxLayout& frame, const BoxView& view);

// Pixels between two boxes side by side.
inline constexpr double kPairGapPx = 24.0;

// What the frame layout (frame_layout.hpp) needs of these options, this snapshot and these panels.
// The heights laid out are s.y_min()..s.y_max(), the walls' whole reach, so a sinusoidal wall stays
// in the picture and the layout is the same in every frame of a run. The header takes
// `header_lines` lines of text (it wraps in frames too narrow for one line).
FrameSpec frame_spec(const RendererOptions& options, const Snapshot& s, const PlotPanels& plots,
                     int header_lines = 1);
// The box of lay_out_frame(frame_spec(...)): a frame too small for the labels gets the box alone
// (BoxLayout::box_only), fitted inside it.
BoxLayout layout_box(const RendererOptions& options, const Snapshot& s, const PlotPanels& plots,
                     int header_lines = 1);

// Greedy line filling, as the header wraps its fields: the line (0, 1, ...) of each item of these
// widths, `gap` apart on a line, so that no line is wider than `room`; an item wider than the room
// gets a line of its own.
std::vector<int> wrap_items(const std::vector<float>& widths, float gap, float room);

}  // namespace vg::render
