#pragma once
// VG_ASSERT(condition, "what must hold"): a contract check for the engine's internal invariants
// (calendar order, list links, cell membership). On in Debug builds (no NDEBUG) and in sanitizer
// builds of any type (VG_ENABLE_ASSERTS, set by VIBROGAS_SANITIZE); in Release it compiles to
// nothing, so the condition is not evaluated and costs no time. A broken contract is a bug, never
// bad input: it prints where and what, then aborts (so a sanitizer or debugger shows the stack).

#if !defined(NDEBUG) || defined(VG_ENABLE_ASSERTS)
#define VG_ASSERTS_ON 1
#include <cstdio>
#include <cstdlib>

namespace vg::detail {
[[noreturn, gnu::cold]] inline void assert_failed(const char* condition, const char* what, const char* file,
                                                  int line) {
    std::fprintf(stderr, "%s:%d: engine contract broken: %s (%s)\n", file, line, what, condition);
    std::abort();
}
}  // namespace vg::detail

#define VG_ASSERT(condition, what) \
    ((condition) ? static_cast<void>(0) : ::vg::detail::assert_failed(#condition, what, __FILE__, __LINE__))
#else
#define VG_ASSERTS_ON 0
#define VG_ASSERT(condition, what) static_cast<void>(0)
#endif
