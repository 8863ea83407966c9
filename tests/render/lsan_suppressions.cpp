// Leak-sanitizer suppressions for the GL test binaries (used only in sanitizer builds): Mesa keeps
// per-process driver state (OSMesa's framebuffer records, llvmpipe's JIT) until exit. Only frames
// inside Mesa's own libraries are suppressed; a leak with any of our frames on top still reports.
extern "C" const char* __lsan_default_suppressions();
extern "C" const char* __lsan_default_suppressions() {
    return "leak:libOSMesa.so\n"
           "leak:libEGL_mesa.so\n"
           "leak:libgallium\n"
           "leak:libLLVM\n"
           "leak:libGLX_mesa.so\n"
           "leak:libglapi.so\n";
}
