#include "render/gl/gl_program.hpp"

#include <algorithm>
#include <cstdio>
#include <optional>
#include <stdexcept>

#include "render/gl/embedded_files.hpp"
#include "render/gl/gl_context.hpp"

namespace vg::render {
namespace {

GLADapiproc load_proc(void* user, const char* name) {
    return reinterpret_cast<GLADapiproc>(static_cast<GlContext*>(user)->get_proc_address(name));
}

// The info log of a shader or program whose `status` (compile or link) is false; nothing when it is
// true. `get` and `get_log` are the shader or the program variants of glGet*iv and glGet*InfoLog.
template <class Get, class GetLog>
std::optional<std::string> failure_log(GLuint id, GLenum status, Get get, GetLog get_log) {
    GLint ok = 0;
    get(id, status, &ok);
    if (ok) return std::nullopt;
    char log[2048] = {};
    get_log(id, sizeof log, nullptr, log);
    return std::string(log);
}

// A shader from VIBROGAS_SHADER_DIR that fails to build is the user's edit, reported as bad input
// on one line (GL info logs span several); a built-in one that fails is a fault of the program.
[[noreturn]] void shader_failure(const std::string& what, const std::string& log) {
    if (const auto dir = shader_dir()) {
        std::string line = log.substr(0, log.find_last_not_of(" \n") + 1);
        std::replace(line.begin(), line.end(), '\n', ' ');
        throw ShaderDirError(what + " (from VIBROGAS_SHADER_DIR=" + *dir + "): " + line +
                             "; fix it, or unset VIBROGAS_SHADER_DIR to use the built-in shaders");
    }
    throw std::runtime_error(what + ": " + log);
}

GLuint compile(GLenum kind, std::string_view file) {
    const std::string source = shader_source(file);
    const GLuint shader = glCreateShader(kind);
    if (shader == 0) throw std::runtime_error("glCreateShader failed (no current GL context?)");
    const char* text = source.c_str();
    glShaderSource(shader, 1, &text, nullptr);
    glCompileShader(shader);
    if (const auto log = failure_log(shader, GL_COMPILE_STATUS, glGetShaderiv, glGetShaderInfoLog)) {
        glDeleteShader(shader);
        shader_failure("shader " + std::string(file) + " does not compile", *log);
    }
    return shader;
}

}  // namespace

std::string activate(GlContext& context) {
    context.make_current();
    const int version = gladLoadGLUserPtr(load_proc, &context);
    if (version == 0) throw RenderUnavailable(context.backend() + ": the GL loader found no GL entry points");
    if (GLAD_VERSION_MAJOR(version) * 10 + GLAD_VERSION_MINOR(version) < 33) {
        throw RenderUnavailable(context.backend() + ": GL 3.3 core is needed, got " + gl_version_string());
    }
    return gl_version_string();
}

std::string gl_version_string() {
    const auto* version = reinterpret_cast<const char*>(glGetString(GL_VERSION));
    const auto* renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
    return std::string(version ? version : "?") + " / " + (renderer ? renderer : "?");
}

void check_gl(const char* where) {
    if (const GLenum e = glGetError(); e != GL_NO_ERROR) {
        char code[16];
        std::snprintf(code, sizeof code, "0x%04x", static_cast<unsigned>(e));
        throw std::runtime_error(std::string("GL error ") + code + " in " + where);
    }
}

void enable_alpha_blending() {
    glEnable(GL_BLEND);
    glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
}

void reset_pass_state() {
    glDisable(GL_BLEND);
    glDisable(GL_SCISSOR_TEST);
    glUseProgram(0);
    glBindVertexArray(0);  // before the element buffer: that binding belongs to the vertex array
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, 0);
    glBindTexture(GL_TEXTURE_2D, 0);
}

void vertex_attribute(GLuint index, GLint components, GLenum type, GLsizei stride, std::size_t offset,
                      GLuint divisor) {
    glEnableVertexAttribArray(index);
    glVertexAttribPointer(index, components, type, type == GL_UNSIGNED_BYTE ? GL_TRUE : GL_FALSE, stride,
                          reinterpret_cast<const void*>(offset));
    if (divisor != 0) glVertexAttribDivisor(index, divisor);
}

Program::Program(std::string_view vertex, std::string_view fragment) {
    // A constructor that throws runs no destructor: every failure path frees what it created.
    const GLuint vs = compile(GL_VERTEX_SHADER, vertex);
    GLuint fs = 0;
    try {
        fs = compile(GL_FRAGMENT_SHADER, fragment);
    } catch (...) {
        glDeleteShader(vs);
        throw;
    }
    id_ = glCreateProgram();
    glAttachShader(id_, vs);
    glAttachShader(id_, fs);
    glLinkProgram(id_);
    glDeleteShader(vs);
    glDeleteShader(fs);
    if (const auto log = failure_log(id_, GL_LINK_STATUS, glGetProgramiv, glGetProgramInfoLog)) {
        glDeleteProgram(id_);
        id_ = 0;
        shader_failure("shaders " + std::string(vertex) + " + " + std::string(fragment) + " do not link",
                       *log);
    }
}

Program::~Program() {
    if (id_ != 0) glDeleteProgram(id_);
}

void VertexBuffers::create(bool with_index) {
    glGenVertexArrays(1, &vao);
    glGenBuffers(1, &vbo);
    if (with_index) glGenBuffers(1, &ibo);
}

void VertexBuffers::destroy() {
    if (ibo != 0) glDeleteBuffers(1, &ibo);
    if (vbo != 0) glDeleteBuffers(1, &vbo);
    if (vao != 0) glDeleteVertexArrays(1, &vao);
    vao = vbo = ibo = 0;
}

Framebuffer::Framebuffer(int width, int height) : width_(width), height_(height) {
    glGenFramebuffers(1, &fbo_);
    glGenRenderbuffers(1, &colour_);
    glBindRenderbuffer(GL_RENDERBUFFER, colour_);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, width, height);
    glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, colour_);
    if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
        throw std::runtime_error("offscreen framebuffer of " + std::to_string(width) + "x" +
                                 std::to_string(height) + " is incomplete");
    }
}

Framebuffer::~Framebuffer() {
    if (colour_ != 0) glDeleteRenderbuffers(1, &colour_);
    if (fbo_ != 0) glDeleteFramebuffers(1, &fbo_);
}

void Framebuffer::bind() const {
    glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
    glViewport(0, 0, width_, height_);
}

void Framebuffer::unbind() {
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

void Framebuffer::read(Image& out) const {
    out.resize(width_, height_);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, fbo_);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, width_, height_, GL_RGBA, GL_UNSIGNED_BYTE, out.rgba.data());
    // GL's row 0 is the bottom one: flip in place (no second frame-sized buffer per frame).
    for (int y = 0; y < height_ / 2; ++y) {
        std::swap_ranges(out.at(0, y), out.at(0, y + 1), out.at(0, height_ - 1 - y));
    }
}

void Framebuffer::blit_to_default(int width, int height) const {
    glBindFramebuffer(GL_READ_FRAMEBUFFER, fbo_);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
    glViewport(0, 0, width, height);
    // Same size: an exact copy; another (a HiDPI window): linear filtering.
    const GLenum filter = width == width_ && height == height_ ? GL_NEAREST : GL_LINEAR;
    glBlitFramebuffer(0, 0, width_, height_, 0, 0, width, height, GL_COLOR_BUFFER_BIT, filter);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

void Framebuffer::copy_to(const Framebuffer& other) const {
    glBindFramebuffer(GL_READ_FRAMEBUFFER, fbo_);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, other.fbo_);
    glBlitFramebuffer(0, 0, width_, height_, 0, 0, other.width_, other.height_, GL_COLOR_BUFFER_BIT,
                      GL_NEAREST);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

void read_default_framebuffer(int width, int height, Image& out) {
    out.resize(width, height);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
    glReadBuffer(GL_BACK);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, out.rgba.data());
    for (int y = 0; y < height / 2; ++y) {
        std::swap_ranges(out.at(0, y), out.at(0, y + 1), out.at(0, height - 1 - y));
    }
    check_gl("reading the window's framebuffer");
}

}  // namespace vg::render
