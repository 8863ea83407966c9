// OSMesa context creation. This is the only file that includes GL/osmesa.h: that header pulls in
// GL/gl.h, which clashes with the glad loader header used by the drawing code.
#include <GL/osmesa.h>

#include <vector>

#include "render/gl_context.hpp"

namespace vg::render {
namespace {

class OsMesaContext final : public GlContext {
public:
    OsMesaContext() {
        const int attribs[] = {OSMESA_FORMAT,        OSMESA_RGBA,  OSMESA_DEPTH_BITS,
                               0,                    OSMESA_STENCIL_BITS, 0,
                               OSMESA_PROFILE,       OSMESA_CORE_PROFILE, OSMESA_CONTEXT_MAJOR_VERSION,
                               3,                    OSMESA_CONTEXT_MINOR_VERSION, 3,
                               0};
        ctx_ = OSMesaCreateContextAttribs(attribs, nullptr);
        if (ctx_ == nullptr) {
            throw RenderUnavailable("OSMesa refused a GL 3.3 core context (is libOSMesa from Mesa >= 12 installed?)");
        }
        // The drawing goes to an FBO; OSMesa still wants a colour buffer to make the context current.
        buffer_.assign(kSide * kSide * 4, 0);
    }
    ~OsMesaContext() override { OSMesaDestroyContext(ctx_); }
    OsMesaContext(const OsMesaContext&) = delete;
    OsMesaContext& operator=(const OsMesaContext&) = delete;

    void make_current() override {
        if (!OSMesaMakeCurrent(ctx_, buffer_.data(), GL_UNSIGNED_BYTE, kSide, kSide)) {
            throw RenderUnavailable("OSMesaMakeCurrent failed");
        }
    }
    Proc get_proc_address(const char* name) const override {
        return reinterpret_cast<Proc>(OSMesaGetProcAddress(name));
    }
    std::string backend() const override { return "OSMesa"; }

private:
    static constexpr int kSide = 16;
    OSMesaContext ctx_ = nullptr;
    std::vector<unsigned char> buffer_;
};

}  // namespace

std::unique_ptr<GlContext> create_osmesa_context() { return std::make_unique<OsMesaContext>(); }

}  // namespace vg::render
