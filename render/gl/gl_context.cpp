#include "render/gl/gl_context.hpp"

namespace vg::render {

std::optional<GlBackend> parse_gl_backend(std::string_view name) {
    if (name == "osmesa") return GlBackend::OsMesa;
    if (name == "egl") return GlBackend::EglSurfaceless;
    return std::nullopt;
}

std::unique_ptr<GlContext> create_context(GlBackend backend) {
    return backend == GlBackend::EglSurfaceless ? create_egl_context() : create_osmesa_context();
}

}  // namespace vg::render
