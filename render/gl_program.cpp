#include "render/gl_program.hpp"

#include <cstring>
#include <stdexcept>
#include <vector>

#include "render/embedded_files.hpp"
#include "render/gl_context.hpp"

namespace vg::render {
namespace {


GLADapiproc load_proc(void* user, const char* name) {
    return reinterpret_cast<GLADapiproc>(static_cast<GlContext*>(user)->get_proc_address(name));
}

GLuint compile(GLenum kind, std::string_view file) {
    const std::string source = shader_source(file);
    const GLuint shader = glCreateShader(kind);
    if (shader == 0) throw std::runtime_error("glCreateShader failed (no current GL context?)");
    const char* text = source.c_str();
    glShaderSource(shader, 1, &text, nullptr);
    glCompileShader(shader);
    GLint ok = 0;
    glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
    if (!ok) {
        char log[2048] = {};
        glGetShaderInfoLog(shader, sizeof log, nullptr, log);
        glDeleteShader(shader);
        throw std::runtime_error("shader " + std::string(file) + " does not compile: " + log);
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
        throw std::runtime_error(std::string("GL error 0x") + std::to_string(e) + " in " + where);
    }
}

Program::Program(std::string_view vertex, std::string_view fragment) {
    const GLuint vs = compile(GL_VERTEX_SHADER, vertex);
    const GLuint fs = compile(GL_FRAGMENT_SHADER, fragment);
    id_ = glCreateProgram();
    glAttachShader(id_, vs);
    glAttachShader(id_, fs);
    glLinkProgram(id_);
    glDeleteShader(vs);
    glDeleteShader(fs);
    GLint ok = 0;
    glGetProgramiv(id_, GL_LINK_STATUS, &ok);
    if (!ok) {
        char log[2048] = {};
        glGetProgramInfoLog(id_, sizeof log, nullptr, log);
        throw std::runtime_error("shaders " + std::string(vertex) + " + " + std::string(fragment) +
                                 " do not link: " + log);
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

void Framebuffer::read(Image& out) const {
    out.resize(width_, height_);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, fbo_);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    std::vector<std::uint8_t> bottom_up(out.rgba.size());
    glReadPixels(0, 0, width_, height_, GL_RGBA, GL_UNSIGNED_BYTE, bottom_up.data());
    const std::size_t row = static_cast<std::size_t>(width_) * 4;
    for (int y = 0; y < height_; ++y) {
        std::memcpy(out.rgba.data() + static_cast<std::size_t>(y) * row,
                    bottom_up.data() + static_cast<std::size_t>(height_ - 1 - y) * row, row);
    }
}

}  // namespace vg::render
