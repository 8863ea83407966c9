// EGL surfaceless context (Mesa's EGL_PLATFORM_SURFACELESS_MESA): no display, no window, no default
// framebuffer (the renderer draws into its own FBO anyway). Like OSMesa, libEGL is opened at run
// time, so a machine without it reports RenderUnavailable rather than failing to start. Only the
// EGL headers are used here; no libGL/libOpenGL is linked, and GL entry points come from
// eglGetProcAddress.
#include "render/gl/gl_context.hpp"

#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <dlfcn.h>

#include <string>

namespace vg::render {
namespace {

struct EglApi {
    void* handle = nullptr;
    PFNEGLGETPROCADDRESSPROC get_proc_address = nullptr;
    PFNEGLGETPLATFORMDISPLAYEXTPROC get_platform_display = nullptr;
    EGLBoolean (*initialize)(EGLDisplay, EGLint*, EGLint*) = nullptr;
    EGLBoolean (*terminate)(EGLDisplay) = nullptr;
    EGLBoolean (*bind_api)(EGLenum) = nullptr;
    EGLBoolean (*choose_config)(EGLDisplay, const EGLint*, EGLConfig*, EGLint, EGLint*) = nullptr;
    EGLContext (*create_context)(EGLDisplay, EGLConfig, EGLContext, const EGLint*) = nullptr;
    EGLBoolean (*destroy_context)(EGLDisplay, EGLContext) = nullptr;
    EGLBoolean (*make_current)(EGLDisplay, EGLSurface, EGLSurface, EGLContext) = nullptr;
};

template <class F>
void resolve(const EglApi& a, const char* name, F& out) {
    out = reinterpret_cast<F>(dlsym(a.handle, name));
    if (out == nullptr) throw RenderUnavailable(std::string("libEGL has no ") + name);
}

const EglApi& egl_api() {
    static const EglApi api = [] {
        EglApi a;
        a.handle = dlopen("libEGL.so.1", RTLD_NOW | RTLD_LOCAL);
        if (a.handle == nullptr) return a;
        resolve(a, "eglGetProcAddress", a.get_proc_address);
        resolve(a, "eglInitialize", a.initialize);
        resolve(a, "eglTerminate", a.terminate);
        resolve(a, "eglBindAPI", a.bind_api);
        resolve(a, "eglChooseConfig", a.choose_config);
        resolve(a, "eglCreateContext", a.create_context);
        resolve(a, "eglDestroyContext", a.destroy_context);
        resolve(a, "eglMakeCurrent", a.make_current);
        a.get_platform_display =
            reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(a.get_proc_address("eglGetPlatformDisplayEXT"));
        return a;
    }();
    if (api.handle == nullptr)
        throw RenderUnavailable("no EGL: cannot open libEGL.so.1 (install libegl1 and libegl-mesa0)");
    if (api.get_platform_display == nullptr) throw RenderUnavailable("EGL has no eglGetPlatformDisplayEXT");
    return api;
}

class EglContext final : public GlContext {
  public:
    EglContext() : api_(egl_api()) {
        display_ = api_.get_platform_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
        EGLint major = 0, minor = 0;
        if (display_ == EGL_NO_DISPLAY || !api_.initialize(display_, &major, &minor)) {
            throw RenderUnavailable("EGL: the surfaceless Mesa platform is not available");
        }
        // glvnd loads Mesa's vendor library on demand; pin it so that GL entry points (and the
        // driver's allocations) stay mapped even if glvnd would unload it.
        dlopen("libEGL_mesa.so.0", RTLD_NOW | RTLD_NOLOAD | RTLD_NODELETE);
        if (!api_.bind_api(EGL_OPENGL_API)) throw RenderUnavailable("EGL: desktop OpenGL is not available");
        const EGLint config_attribs[] = {EGL_SURFACE_TYPE,
                                         EGL_PBUFFER_BIT,
                                         EGL_RENDERABLE_TYPE,
                                         EGL_OPENGL_BIT,
                                         EGL_RED_SIZE,
                                         8,
                                         EGL_GREEN_SIZE,
                                         8,
                                         EGL_BLUE_SIZE,
                                         8,
                                         EGL_NONE};
        EGLConfig config = nullptr;
        EGLint count = 0;
        if (!api_.choose_config(display_, config_attribs, &config, 1, &count) || count < 1) {
            api_.terminate(display_);
            throw RenderUnavailable("EGL: no OpenGL config on the surfaceless platform");
        }
        const EGLint context_attribs[] = {EGL_CONTEXT_MAJOR_VERSION,
                                          3,
                                          EGL_CONTEXT_MINOR_VERSION,
                                          3,
                                          EGL_CONTEXT_OPENGL_PROFILE_MASK,
                                          EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                                          EGL_NONE};
        context_ = api_.create_context(display_, config, EGL_NO_CONTEXT, context_attribs);
        if (context_ == EGL_NO_CONTEXT) {
            api_.terminate(display_);
            throw RenderUnavailable("EGL refused a GL 3.3 core context");
        }
    }
    ~EglContext() override {
        api_.make_current(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
        api_.destroy_context(display_, context_);
        // No eglTerminate: it unloads Mesa's DRI driver, whose per-process allocations then show
        // as leaks of an unknown module; the display is process-wide and reused by the next context.
    }
    EglContext(const EglContext&) = delete;
    EglContext& operator=(const EglContext&) = delete;

    void make_current() override {
        if (!api_.make_current(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_)) {
            throw RenderUnavailable("eglMakeCurrent failed (no surfaceless context support?)");
        }
    }
    Proc get_proc_address(const char* name) const override {
        return reinterpret_cast<Proc>(api_.get_proc_address(name));
    }
    std::string backend() const override { return "EGL surfaceless"; }

  private:
    const EglApi& api_;
    EGLDisplay display_ = EGL_NO_DISPLAY;
    EGLContext context_ = EGL_NO_CONTEXT;
};

}  // namespace

std::unique_ptr<GlContext> create_egl_context() {
    return std::make_unique<EglContext>();
}

}  // namespace vg::render
