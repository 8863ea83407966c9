// OSMesa context creation. This is the only file that includes GL/osmesa.h: that header pulls in
// GL/gl.h, which clashes with the glad loader header used by the drawing code.
//
// libOSMesa is opened at run time (dlopen), not linked: a machine without it gets a clear
// RenderUnavailable ("no OSMesa") instead of a loader failure before main(). VIBROGAS_OSMESA_LIBRARY
// names another library file to open (also used by the tests to simulate a missing OSMesa).
#include <GL/osmesa.h>
#include <dlfcn.h>

#include <cstdlib>
#include <string>
#include <vector>

#include "render/gl/gl_context.hpp"

namespace vg::render {
namespace {

// The few OSMesa entry points we call, resolved from the library opened at run time.
struct OsMesaApi {
    void* handle = nullptr;
    OSMesaContext (*create)(const int*, OSMesaContext) = nullptr;
    GLboolean (*make_current)(OSMesaContext, void*, GLenum, GLsizei, GLsizei) = nullptr;
    void (*destroy)(OSMesaContext) = nullptr;
    OSMESAproc (*get_proc_address)(const char*) = nullptr;
    std::string failure;  // why no library could be opened (the names tried, the loader's reason)
};

template <class F>
void resolve(void* handle, const char* name, F& out) {
    out = reinterpret_cast<F>(dlsym(handle, name));
    if (out == nullptr) throw RenderUnavailable(std::string("the OSMesa library has no ") + name);
}

// Opened once per process and kept open (GL entry points point into it).
const OsMesaApi& osmesa_api() {
    static const OsMesaApi api = [] {
        OsMesaApi a;
        std::vector<std::string> names;
        if (const char* env = std::getenv("VIBROGAS_OSMESA_LIBRARY"); env != nullptr && *env != '\0') {
            names.emplace_back(env);
        } else {
            names = {"libOSMesa.so.8", "libOSMesa.so.6", "libOSMesa.so"};
        }
        std::string reason;
        for (const std::string& name : names) {
            a.handle = dlopen(name.c_str(), RTLD_NOW | RTLD_LOCAL);
            if (a.handle != nullptr) break;
            if (const char* e = dlerror()) reason = e;
        }
        if (a.handle == nullptr) {
            a.failure = names.size() == 1 ? "cannot open VIBROGAS_OSMESA_LIBRARY=" + names[0] + " (" +
                                                reason + "); fix the path or unset it"
                                          : "cannot open libOSMesa (" + reason +
                                                "); install libosmesa6, or set "
                                                "VIBROGAS_OSMESA_LIBRARY to the library";
            return a;
        }
        resolve(a.handle, "OSMesaCreateContextAttribs", a.create);
        resolve(a.handle, "OSMesaMakeCurrent", a.make_current);
        resolve(a.handle, "OSMesaDestroyContext", a.destroy);
        resolve(a.handle, "OSMesaGetProcAddress", a.get_proc_address);
        return a;
    }();
    if (api.handle == nullptr) {
        throw RenderUnavailable("no OSMesa: " + api.failure);
    }
    return api;
}

class OsMesaContext final : public GlContext {
  public:
    OsMesaContext() : api_(osmesa_api()) {
        const int attribs[] = {OSMESA_FORMAT,
                               OSMESA_RGBA,
                               OSMESA_DEPTH_BITS,
                               0,
                               OSMESA_STENCIL_BITS,
                               0,
                               OSMESA_PROFILE,
                               OSMESA_CORE_PROFILE,
                               OSMESA_CONTEXT_MAJOR_VERSION,
                               3,
                               OSMESA_CONTEXT_MINOR_VERSION,
                               3,
                               0};
        ctx_ = api_.create(attribs, nullptr);
        if (ctx_ == nullptr) {
            throw RenderUnavailable(
                "OSMesa refused a GL 3.3 core context (is libOSMesa from Mesa >= 12 installed?)");
        }
        // The drawing goes to an FBO; OSMesa still wants a colour buffer to make the context current.
        buffer_.assign(kSide * kSide * 4, 0);
    }
    ~OsMesaContext() override { api_.destroy(ctx_); }
    OsMesaContext(const OsMesaContext&) = delete;
    OsMesaContext& operator=(const OsMesaContext&) = delete;

    void make_current() override {
        if (!api_.make_current(ctx_, buffer_.data(), GL_UNSIGNED_BYTE, kSide, kSide)) {
            throw RenderUnavailable("OSMesaMakeCurrent failed");
        }
    }
    Proc get_proc_address(const char* name) const override {
        return reinterpret_cast<Proc>(api_.get_proc_address(name));
    }
    std::string backend() const override { return "OSMesa"; }

  private:
    static constexpr int kSide = 16;
    const OsMesaApi& api_;
    OSMesaContext ctx_ = nullptr;
    std::vector<unsigned char> buffer_;
};

}  // namespace

std::unique_ptr<GlContext> create_osmesa_context() {
    return std::make_unique<OsMesaContext>();
}

}  // namespace vg::render
