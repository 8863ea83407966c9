#include "render/draw/disk_renderer.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>

#include "render/draw/colour_modes.hpp"

namespace vg::render {
namespace {

constexpr int wall_code(WallKind kind) {
    switch (kind) {
        case WallKind::Sawtooth:
            return 0;
        case WallKind::Sinusoidal:
            return 4;
        case WallKind::Thermal:
            return 1;
        case WallKind::Elastic:
            return 2;
        case WallKind::Periodic:
            return 3;
    }
    return 0;
}

// Heights of the wall surfaces drawn now: fixed walls at y = 0 and y = ly, a sinusoidal wall where
// it is (wall_y).
struct WallHeights {
    double bottom, top;
};
WallHeights wall_heights(const Snapshot& s) {
    return {s.bottom == WallKind::Sinusoidal ? s.wall_y[0] : 0.0,
            s.top == WallKind::Sinusoidal ? s.wall_y[1] : s.ly};
}

// Scissor to the gas between the walls as they are now, inside the heights laid out: the box
// background, disks, trails and arrows stop at a wall wherever it has moved to.
// The scissor rectangle {x, y, w, h}, cut to `clip` when it has a width (a zoomed view).
void scissor(long x, long y, long w, long h, const int* clip) {
    if (clip[2] > 0) {
        const long x1 = std::min<long>(x + w, clip[0] + clip[2]),
                   y1 = std::min<long>(y + h, clip[1] + clip[3]);
        x = std::max<long>(x, clip[0]);
        y = std::max<long>(y, clip[1]);
        w = std::max<long>(0, x1 - x);
        h = std::max<long>(0, y1 - y);
    }
    glScissor(static_cast<GLint>(x), static_cast<GLint>(y), static_cast<GLsizei>(w), static_cast<GLsizei>(h));
}

void scissor_gas(const Snapshot& s, const BoxLayout& box, const int* clip) {
    const WallHeights w = wall_heights(s);
    double lo = std::max(box.y_min, w.bottom), hi = std::min(box.y_max, w.top);
    if (!(hi > lo)) {  // wall heights not filled in (a hand-built snapshot): the whole layout
        lo = box.y_min;
        hi = box.y_max;
    }
    scissor(std::lround(box.gl_origin_x()), std::lround(box.gl_y(lo)), std::lround(box.width_px()),
            std::lround(box.scale * (hi - lo)), clip);
}

// Where a disk of radius r at p is drawn: itself, and once more one period across each periodic
// edge it overlaps (x always, y in a y-periodic box; corners included). Arrows follow the same images.
struct Images {
    Vec2 at[9];
    int count = 0;
};
Images periodic_images(const Snapshot& s, Vec2 p, double r) {
    const bool periodic_x = s.lx > 0;
    const bool periodic_y = s.bottom == WallKind::Periodic && s.ly > 0;
    double xs[3] = {p.x, 0, 0}, ys[3] = {p.y, 0, 0};
    int nx = 1, ny = 1;
    if (periodic_x && p.x < r) xs[nx++] = p.x + s.lx;
    if (periodic_x && p.x > s.lx - r) xs[nx++] = p.x - s.lx;
    if (periodic_y && p.y < r) ys[ny++] = p.y + s.ly;
    if (periodic_y && p.y > s.ly - r) ys[ny++] = p.y - s.ly;
    Images images;
    for (int ky = 0; ky < ny; ++ky) {
        for (int kx = 0; kx < nx; ++kx) images.at[images.count++] = Vec2{xs[kx], ys[ky]};
    }
    return images;
}

// A disk under 1.5 px of radius gets no outline (disk.frag): a pale colour there would vanish into
// the pale box, so it is darkened to a luminance of at most 0.7, keeping its hue.
Rgba8 visible_when_tiny(Rgba8 c) {
    const double luminance = (0.2126 * c.r + 0.7152 * c.g + 0.0722 * c.b) / 255.0;
    if (luminance <= 0.7) return c;
    const double k = 0.7 / luminance;
    auto dim = [k](std::uint8_t v) { return static_cast<std::uint8_t>(std::lround(k * v)); };
    return {dim(c.r), dim(c.g), dim(c.b), c.a};
}

double radius_of(const Snapshot& s, std::size_t i) {
    return 0.5 * (s.species.empty() ? 1.0 : s.species[s.species_of[i]].diameter);
}

void set_box_uniforms(const Program& p, const BoxLayout& box, int width, int height) {
    glUniform2f(p.uniform("u_origin"), static_cast<float>(box.gl_origin_x()),
                static_cast<float>(box.gl_origin_y()));
    glUniform1f(p.uniform("u_scale"), static_cast<float>(box.scale));
    glUniform2f(p.uniform("u_viewport"), static_cast<float>(width), static_cast<float>(height));
}

}  // namespace

DiskRenderer::DiskRenderer()
    : disks_("disk.vert", "disk.frag"), walls_("wall.vert", "wall.frag"), lines_("line.vert", "line.frag") {
    disk_buffers_.create(false);
    glBindVertexArray(disk_buffers_.vao);
    glBindBuffer(GL_ARRAY_BUFFER, disk_buffers_.vbo);
    const auto stride = static_cast<GLsizei>(sizeof(Instance));
    vertex_attribute(0, 2, GL_FLOAT, stride, offsetof(Instance, x), 1);
    vertex_attribute(1, 1, GL_FLOAT, stride, offsetof(Instance, r), 1);
    vertex_attribute(2, 4, GL_UNSIGNED_BYTE, stride, offsetof(Instance, colour), 1);
    vertex_attribute(3, 1, GL_FLOAT, stride, offsetof(Instance, ring), 1);

    line_buffers_.create(false);
    glBindVertexArray(line_buffers_.vao);
    glBindBuffer(GL_ARRAY_BUFFER, line_buffers_.vbo);
    const auto line_stride = static_cast<GLsizei>(sizeof(LineVertex));
    vertex_attribute(0, 2, GL_FLOAT, line_stride, offsetof(LineVertex, x));
    vertex_attribute(1, 4, GL_UNSIGNED_BYTE, line_stride, offsetof(LineVertex, colour));

    glGenVertexArrays(1, &empty_vao_);
    glBindVertexArray(0);
    check_gl("DiskRenderer setup");
}

DiskRenderer::~DiskRenderer() {
    disk_buffers_.destroy();
    line_buffers_.destroy();
    if (empty_vao_ != 0) glDeleteVertexArrays(1, &empty_vao_);
}

void DiskRenderer::draw(const Snapshot& s, const std::vector<Rgba8>& colours, const BoxLayout& box, int width,
                        int height, const BoxDrawOptions& options,
                        const std::vector<std::uint8_t>& outline_only) {
    // Box background (scissored to the box) and walls (outside it).
    scissor_gas(s, box, options.clip);
    glEnable(GL_SCISSOR_TEST);
    glClearColor(kBoxBackground.r / 255.0f, kBoxBackground.g / 255.0f, kBoxBackground.b / 255.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glDisable(GL_SCISSOR_TEST);
    enable_alpha_blending();
    if (options.clip[2] > 0) {  // zoomed: the walls' bands are cut to the view too
        scissor(options.clip[0], options.clip[1], options.clip[2], options.clip[3], options.clip);
        glEnable(GL_SCISSOR_TEST);
    }
    draw_walls(s, box, width, height);
    glDisable(GL_SCISSOR_TEST);

    // Disks and their periodic images across x (and across y in a y-periodic box, corners
    // included); the same scissor cuts them at the box edges.
    instances_.clear();
    instances_.reserve(s.size() + s.size() / 8);
    for (std::size_t i = 0; i < s.size(); ++i) {
        const double r = radius_of(s, i);
        Rgba8 c = i < colours.size() ? colours[i] : Rgba8{128, 128, 128, 255};
        float ring = i < outline_only.size() && outline_only[i] != 0 ? 1.0f : 0.0f;
        if (r * box.scale < 1.5) {
            c = visible_when_tiny(c);
            // Too small for a ring: a faint dot, below the filled disks in weight.
            if (ring > 0) c = {200, 200, 200, 255}, ring = 0.0f;
        }
        // At least a pixel of radius however small the disks are in the frame, so each one shows.
        const auto drawn_r = static_cast<float>(std::max(r, 1.0 / box.scale));
        const Images images = periodic_images(s, s.position[i], r);
        for (int k = 0; k < images.count; ++k) {
            const Vec2 p = images.at[k];
            instances_.push_back({static_cast<float>(p.x), static_cast<float>(p.y), drawn_r, c, ring});
        }
    }
    scissor_gas(s, box, options.clip);
    glEnable(GL_SCISSOR_TEST);
    disks_.use();
    set_box_uniforms(disks_, box, width, height);
    glUniform1f(disks_.uniform("u_outline_px"), std::max(1.0f, options.ui_scale));
    glBindVertexArray(disk_buffers_.vao);
    glBindBuffer(GL_ARRAY_BUFFER, disk_buffers_.vbo);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(instances_.size() * sizeof(Instance)),
                 instances_.data(), GL_STREAM_DRAW);
    glDrawArraysInstanced(GL_TRIANGLE_STRIP, 0, 4, static_cast<GLsizei>(instances_.size()));

    // Trails (oldest faintest) and velocity arrows.
    line_vertices_.clear();
    if (options.trail > 0) add_trails(s, options.trail);
    if (options.arrows && s.size() > 0) add_arrows(s);
    if (!line_vertices_.empty()) {
        glLineWidth(std::max(1.0f, options.ui_scale));
        draw_lines(box, width, height);
        glLineWidth(1.0f);
    }
    reset_pass_state();
    check_gl("DiskRenderer::draw");
}

void DiskRenderer::add_line(Vec2 a, Vec2 b, Rgba8 colour) {
    line_vertices_.push_back({static_cast<float>(a.x), static_cast<float>(a.y), colour});
    line_vertices_.push_back({static_cast<float>(b.x), static_cast<float>(b.y), colour});
}

void DiskRenderer::add_trails(const Snapshot& s, int trail) {
    history_.push_back(s.position);
    while (history_.size() > static_cast<std::size_t>(trail) + 1) history_.pop_front();
    const bool periodic_y = s.bottom == WallKind::Periodic;
    for (std::size_t h = 1; h < history_.size(); ++h) {
        const auto& a = history_[h - 1];
        const auto& b = history_[h];
        if (a.size() != b.size()) continue;
        const Rgba8 ink{40, 40, 40, static_cast<std::uint8_t>(40 + 160 * h / history_.size())};
        for (std::size_t i = 0; i < b.size(); ++i) {
            // A step longer than half the box is a wrap across a periodic edge, not a path.
            if (std::fabs(b[i].x - a[i].x) > 0.5 * s.lx) continue;
            if (periodic_y && std::fabs(b[i].y - a[i].y) > 0.5 * s.ly) continue;
            add_line(a[i], b[i], ink);
        }
    }
}

void DiskRenderer::add_arrows(const Snapshot& s) {
    double v2 = 0;
    for (const Vec2& v : s.velocity) v2 += norm2(v);
    const double vrms = std::sqrt(v2 / static_cast<double>(s.size()));
    const double k = vrms > 0 ? 1.5 / vrms : 0.0;  // an rms-speed arrow is 1.5 diameters long
    const Rgba8 ink{20, 20, 20, 230};
    // Arrow head: two strokes of 30% length at +-25 degrees.
    const double c = std::cos(0.436), sn = std::sin(0.436);
    for (std::size_t i = 0; i < s.size(); ++i) {
        const Vec2 d = k * s.velocity[i];
        const Images images = periodic_images(s, s.position[i], radius_of(s, i));
        for (int m = 0; m < images.count; ++m) {
            const Vec2 a = images.at[m];
            const Vec2 b = a + d;
            add_line(a, b, ink);
            if (norm(d) > 0) {
                const Vec2 u = (-0.3) * d;
                for (double sgn : {1.0, -1.0})
                    add_line(b, b + Vec2{c * u.x - sgn * sn * u.y, sgn * sn * u.x + c * u.y}, ink);
            }
        }
    }
}

void DiskRenderer::draw_lines(const BoxLayout& box, int width, int height) {
    lines_.use();
    set_box_uniforms(lines_, box, width, height);
    glBindVertexArray(line_buffers_.vao);
    glBindBuffer(GL_ARRAY_BUFFER, line_buffers_.vbo);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(line_vertices_.size() * sizeof(LineVertex)),
                 line_vertices_.data(), GL_STREAM_DRAW);
    glDrawArrays(GL_LINES, 0, static_cast<GLsizei>(line_vertices_.size()));
}

void DiskRenderer::draw_walls(const Snapshot& s, const BoxLayout& box, int width, int height) {
    walls_.use();
    glUniform2f(walls_.uniform("u_viewport"), static_cast<float>(width), static_cast<float>(height));
    glBindVertexArray(empty_vao_);
    // Fixed walls sit at y = 0 and y = ly; a sinusoidal wall is drawn where it is now (wall_y),
    // which the layout keeps inside the frame (it covers the walls' reach).
    const WallHeights w = wall_heights(s);
    const auto x0 = static_cast<float>(std::lround(box.gl_origin_x()));
    const auto x1 = static_cast<float>(std::lround(box.gl_origin_x() + box.width_px()));
    const auto y0 = static_cast<float>(std::lround(box.gl_origin_y() + box.scale * w.bottom));
    const auto y1 = static_cast<float>(std::lround(box.gl_origin_y() + box.scale * w.top));
    const auto t = static_cast<float>(box.wall_px);
    auto band = [&](WallKind kind, float ya, float yb, float inward) {
        glUniform4f(walls_.uniform("u_rect"), x0, ya, x1, yb);
        glUniform1i(walls_.uniform("u_kind"), wall_code(kind));
        glUniform1f(walls_.uniform("u_inward"), inward);
        glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
    };
    band(s.bottom, y0 - t, y0, +1.0f);
    band(s.top, y1, y1 + t, -1.0f);
}

}  // namespace vg::render
