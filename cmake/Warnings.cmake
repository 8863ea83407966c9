# Project-wide compile settings applied through an interface target, so third-party code is untouched.
add_library(vibrogas_warnings INTERFACE)
target_compile_options(vibrogas_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion)
if(VIBROGAS_WERROR)
  target_compile_options(vibrogas_warnings INTERFACE -Werror)
endif()

# Same bits at every optimisation level: no fused multiply-add contraction.
add_compile_options(-ffp-contract=off)

if(VIBROGAS_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# ThreadSanitizer cannot share a build with AddressSanitizer. scripts/test.sh runs the tests of
# label "threads" in such a build, with tests/tsan_suppressions.txt for Mesa's own libraries.
if(VIBROGAS_TSAN)
  if(VIBROGAS_SANITIZE)
    message(FATAL_ERROR "VIBROGAS_TSAN and VIBROGAS_SANITIZE cannot be combined: use two build folders")
  endif()
  add_compile_options(-fsanitize=thread -fno-omit-frame-pointer)
  add_link_options(-fsanitize=thread)
endif()
