#pragma once
// The renderer: one frame = header (one line, or more in a narrow frame), the box (walls by kind, disks
// coloured by a mode, optional arrows and trails), a colour bar, and plots beside the box sharing its y axis.
// Draws into its own framebuffer and reads the picture back into an Image.
//
//   auto context = vg::render::create_osmesa_context();   // throws RenderUnavailable
//   vg::render::activate(*context);
//   vg::render::Renderer renderer(options);
//   renderer.render(snapshot, info, panels, image);

#include <memory>
#include <string>
#include <vector>

#include "engine/snapshot.hpp"
#include "render/color_modes.hpp"
#include "render/image.hpp"
#include "render/layout.hpp"
#include "render/plot.hpp"

namespace vg::render {

struct SceneOptions {
    int width = 1280, height = 720;  // frame size in pixels
    ColorMode color = ColorMode::Species;
    ColorRange range;     // fixed colour range (unset = from each frame's data)
    bool arrows = false;  // velocity arrows
    int trail = 0;        // number of past frames joined into trails (0 = none)
    bool header = true;   // header line with time, collisions, rate and parameters
    bool colour_bar = true;
};

// The header line's content that a snapshot does not hold.
struct FrameInfo {
    double collisions_per_second = -1.0;  // wall-clock rate measured by the caller; < 0 = not shown
    std::string parameters;               // key parameters, e.g. "N=500 eta0=0.04 alpha=0.9"
};

// Smallest and largest frame sizes accepted (the renderer's framebuffer limit is larger).
inline constexpr int kMinFrameSide = 64;
inline constexpr int kMaxFrameSide = 8192;

class Renderer {
  public:
    // Requires a current GL context on which activate() succeeded. Throws std::invalid_argument for
    // a size outside [kMinFrameSide, kMaxFrameSide].
    explicit Renderer(const SceneOptions& options);
    ~Renderer();
    Renderer(const Renderer&) = delete;
    Renderer& operator=(const Renderer&) = delete;

    void render(const Snapshot& s, const FrameInfo& info, const PlotPanels& plots, Image& out);

    // Where the box was drawn in the last frame.
    const BoxLayout& box_layout() const { return box_; }
    const ColorScale& colour_scale() const { return scale_; }
    const SceneOptions& options() const { return options_; }

  private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
    SceneOptions options_;
    int header_lines_ = 1;  // most lines of any header so far
    BoxLayout box_;
    ColorScale scale_;
};

// Lays the box of `s` out in a frame: header on top, the box on the left at the largest size that
// leaves room for the colour bar and the plot panels (a smaller share when there are many panels).
// The heights laid out are s.y_min()..s.y_max(), the walls' whole reach, so a sinusoidal wall stays
// in the picture and the layout is the same in every frame of a run. A frame too small for the
// labels gets the box alone (BoxLayout::box_only), fitted inside it.
// The header takes `header_lines` lines of text (it wraps in frames too narrow for one line).
BoxLayout layout_box(const SceneOptions& options, const Snapshot& s, const PlotPanels& plots,
                     int header_lines = 1);

// Greedy line filling, as the header wraps its fields: the line (0, 1, ...) of each item of these
// widths, `gap` apart on a line, so that no line is wider than `room`; an item wider than the room
// gets a line of its own.
std::vector<int> wrap_items(const std::vector<float>& widths, float gap, float room);

}  // namespace vg::render
