#pragma once
// The GL context layer: a small interface so that OSMesa (offscreen, the default), an EGL
// surfaceless context or the explorer's window can stand behind the same drawing code.
// Drawing always goes into a framebuffer object of the renderer, never into a default framebuffer,
// so a context needs no size of its own.

#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>

#include "engine/enum_names.hpp"

namespace vg::render {

// No usable renderer on this machine (no OSMesa, context creation refused, GL too old).
class RenderUnavailable : public std::runtime_error {
  public:
    using std::runtime_error::runtime_error;
};

class GlContext {
  public:
    using Proc = void (*)();
    virtual ~GlContext() = default;
    // Makes the context current on the calling thread.
    virtual void make_current() = 0;
    // Entry point lookup for the GL loader.
    virtual Proc get_proc_address(const char* name) const = 0;
    // Back end name, e.g. "OSMesa".
    virtual std::string backend() const = 0;
};

// A GL 3.3 core context rendered by Mesa in main memory. Throws RenderUnavailable.
std::unique_ptr<GlContext> create_osmesa_context();

// A GL 3.3 core context on Mesa's EGL surfaceless platform (no display needed). Throws
// RenderUnavailable.
std::unique_ptr<GlContext> create_egl_context();

enum class GlBackend { OsMesa, EglSurfaceless };
// The names --backend takes.
inline constexpr Choice<GlBackend> kGlBackends[] = {{"osmesa", GlBackend::OsMesa},
                                                    {"egl", GlBackend::EglSurfaceless}};
std::optional<GlBackend> parse_gl_backend(std::string_view name);
std::unique_ptr<GlContext> create_context(GlBackend backend);

// Makes `context` current and loads the GL entry points through it (glad2). Throws RenderUnavailable
// when the loader fails or GL is older than 3.3. Returns e.g. "4.5 (Core Profile) Mesa 22.3.6 / llvmpipe".
std::string activate(GlContext& context);

// The GL_VERSION and GL_RENDERER of the current context (after activate()).
std::string gl_version_string();

}  // namespace vg::render
