#include "render/gl/gl_context.hpp"

namespace vg::render {

std::optional<GlBackend> parse_gl_backend(std::string_view name) {
    return value_of(kGlBackends, name);
}

std::unique_ptr<GlContext> create_context(GlBackend backend) {
    return backend == GlBackend::EglSurfaceless ? create_egl_context() : create_osmesa_context();
}

}  // namespace vg::render
