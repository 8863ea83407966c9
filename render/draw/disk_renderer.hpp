#pragma once
// Internal: draws the box of one snapshot with GL: background, walls by kind, instanced disks with
// their periodic images (across x, and across y in a y-periodic box), velocity arrows and trails.
// Requires a current context.

#include <cstdint>
#include <deque>
#include <vector>

#include "engine/snapshot.hpp"
#include "render/draw/colourmap.hpp"
#include "render/draw/layout.hpp"
#include "render/gl/gl_program.hpp"

namespace vg::render {

struct BoxDrawOptions {
    bool arrows = false;  // velocity arrows, length 1.5 sigma at the rms speed
    int trail = 0;        // past positions joined by fading lines (0 = none)
    // A zoomed view: everything (walls included) is cut to this rectangle of GL pixels
    // {x, y, width, height}; width 0 = no cut (the whole box is in view).
    int clip[4] = {0, 0, 0, 0};
    // Disk outlines and arrow and trail lines are this many pixels wide (the frame's ui scale).
    float ui_scale = 1.0f;
};

class DiskRenderer {
  public:
    DiskRenderer();
    ~DiskRenderer();
    DiskRenderer(const DiskRenderer&) = delete;
    DiskRenderer& operator=(const DiskRenderer&) = delete;

    // `box` gives the box in framebuffer pixels (bottom-left origin); viewport is the frame size.
    // Disks with outline_only[i] != 0 are drawn as a ring of their colour (empty = all filled).
    // A pass: it follows the GL state rule at the top of draw/renderer.cpp.
    void draw(const Snapshot& s, const std::vector<Rgba8>& colours, const BoxLayout& box, int width,
              int height, const BoxDrawOptions& options, const std::vector<std::uint8_t>& outline_only = {});

  private:
    struct Instance {
        float x, y, r;
        Rgba8 colour;
        float ring;  // 1 = outline only, 0 = filled
    };
    struct LineVertex {
        float x, y;
        Rgba8 colour;
    };
    void draw_walls(const Snapshot& s, const BoxLayout& box, int width, int height);
    // Line segments in box coordinates, collected into line_vertices_ and drawn by draw_lines().
    void add_line(Vec2 a, Vec2 b, Rgba8 colour);
    void add_trails(const Snapshot& s, int trail);
    void add_arrows(const Snapshot& s);
    void draw_lines(const BoxLayout& box, int width, int height);

    Program disks_, walls_, lines_;
    VertexBuffers disk_buffers_, line_buffers_;
    GLuint empty_vao_ = 0;
    std::vector<Instance> instances_;
    std::vector<LineVertex> line_vertices_;
    std::deque<std::vector<Vec2>> history_;  // past positions for trails, newest last
};

}  // namespace vg::render
