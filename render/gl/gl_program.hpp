#pragma once
// Internal GL helpers: shader programs built from embedded sources, an offscreen framebuffer,
// and RAII names for buffers and vertex arrays. Requires a current context (see gl_context.hpp).

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <utility>

#include "render/gl/gl.hpp"
#include "render/output/image.hpp"

namespace vg::render {

class Program {
  public:
    Program() = default;
    // Compiles and links shaders/<vertex> and shaders/<fragment>; throws std::runtime_error with
    // the compiler log and the file name.
    Program(std::string_view vertex, std::string_view fragment);
    ~Program();
    Program(Program&& o) noexcept : id_(std::exchange(o.id_, 0)) {}
    Program& operator=(Program&& o) noexcept {
        std::swap(id_, o.id_);
        return *this;
    }

    void use() const { glUseProgram(id_); }
    GLint uniform(const char* name) const { return glGetUniformLocation(id_, name); }
    GLuint id() const { return id_; }

  private:
    GLuint id_ = 0;
};

// A vertex array with one dynamic vertex buffer (and optionally an index buffer).
struct VertexBuffers {
    GLuint vao = 0, vbo = 0, ibo = 0;
    void create(bool with_index);
    void destroy();
};

// An RGBA8 colour attachment of a given size; drawing goes here, readback comes from here.
class Framebuffer {
  public:
    Framebuffer() = default;
    Framebuffer(int width, int height);  // throws std::runtime_error when incomplete
    ~Framebuffer();
    Framebuffer(const Framebuffer&) = delete;
    Framebuffer& operator=(const Framebuffer&) = delete;

    void bind() const;     // the draw target, and a viewport of its size
    static void unbind();  // back to the context's own framebuffer (a frame's passes are done)
    // Reads the pixels into `out`, flipped so that row 0 is the top of the picture.
    void read(Image& out) const;
    // Copies the picture into the context's own framebuffer (a window's back buffer), scaled to
    // width x height pixels: how the explorer's window shows the frame without drawing it again.
    void blit_to_default(int width, int height) const;
    // Copies the picture into `other` (of the same size).
    void copy_to(const Framebuffer& other) const;
    int width() const { return width_; }
    int height() const { return height_; }

  private:
    GLuint fbo_ = 0, colour_ = 0;
    int width_ = 0, height_ = 0;
};

// Reads width x height pixels of the context's own framebuffer (a window's back buffer) into
// `out`, row 0 at the top: what a window shows, for tests that compare it with the frame.
void read_default_framebuffer(int width, int height, Image& out);

// Throws std::runtime_error naming `where` when glGetError reports a problem.
void check_gl(const char* where);

// The blending every layer uses: straight alpha for colour, and alpha that stays 255 on an opaque
// background at anti-aliased edges (PNG alpha).
void enable_alpha_blending();

// The end of a pass (the rule at the top of draw/renderer.cpp): blending and scissor test off, no
// program, vertex array, buffer or texture bound.
void reset_pass_state();

// Enables vertex attribute `index` of the bound vertex array, read from the bound GL_ARRAY_BUFFER
// at `offset` bytes into each `stride`-byte record: floats as they are, unsigned bytes normalised
// to [0, 1] (colours). A non-zero `divisor` makes it per instance.
void vertex_attribute(GLuint index, GLint components, GLenum type, GLsizei stride, std::size_t offset,
                      GLuint divisor = 0);

}  // namespace vg::render
