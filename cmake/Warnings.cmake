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
