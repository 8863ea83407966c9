# The offscreen renderer: GL context (OSMesa), disks and plots, PNG and movie sinks.
# GL entry points come from a glad2 loader generated at build time from Debian's python3-glad;
# libGL is never linked (it would shadow OSMesa's entry points, see shared STACK.md), and libOSMesa
# is opened at run time (gl/osmesa_context.cpp) so that a machine without it gets a clear error.
find_package(PkgConfig REQUIRED)
find_package(Threads REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
# EGL headers only (libEGL is opened at run time, like OSMesa), for `--backend egl`.
pkg_check_modules(EGL REQUIRED egl)
pkg_check_modules(PNG REQUIRED IMPORTED_TARGET libpng)
pkg_check_modules(LIBAV REQUIRED IMPORTED_TARGET GLOBAL libavformat libavcodec libswscale libavutil)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
find_program(GLAD_EXECUTABLE glad REQUIRED)

# --- glad2 GL 3.3 core loader, generated offline (--reproducible uses the bundled Khronos XML).
set(GLAD_DIR ${CMAKE_CURRENT_BINARY_DIR}/glad)
add_custom_command(
  OUTPUT ${GLAD_DIR}/src/gl.c ${GLAD_DIR}/include/glad/gl.h
  COMMAND ${GLAD_EXECUTABLE} --api gl:core=3.3 --out-path ${GLAD_DIR} --quiet --reproducible c
  COMMENT "Generating the glad2 GL 3.3 core loader"
  VERBATIM)
add_library(vibrogas_glad STATIC ${GLAD_DIR}/src/gl.c)
target_include_directories(vibrogas_glad SYSTEM PUBLIC ${GLAD_DIR}/include)
set_target_properties(vibrogas_glad PROPERTIES POSITION_INDEPENDENT_CODE ON)

# --- Shaders and colourmaps embedded into the binary.
file(GLOB VIBROGAS_SHADERS CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/shaders/*.vert
     ${PROJECT_SOURCE_DIR}/shaders/*.frag)
file(GLOB VIBROGAS_COLOURMAPS CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/assets/colourmaps/*.csv)
set(EMBED_CPP ${CMAKE_CURRENT_BINARY_DIR}/generated/embedded_files.cpp)
add_custom_command(
  OUTPUT ${EMBED_CPP}
  COMMAND ${CMAKE_COMMAND} -DOUT=${EMBED_CPP} "-DFILES=${VIBROGAS_SHADERS};${VIBROGAS_COLOURMAPS}"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/embed_files.cmake
  DEPENDS ${VIBROGAS_SHADERS} ${VIBROGAS_COLOURMAPS} ${CMAKE_CURRENT_SOURCE_DIR}/cmake/embed_files.cmake
          ${PROJECT_SOURCE_DIR}/cmake/EmbedBytes.cmake
  COMMENT "Embedding shaders and colourmaps"
  VERBATIM)

add_library(vibrogas_render STATIC
  ${EMBED_CPP}
  # gl/: contexts, the loader, shader programs and the framebuffer, embedded files
  gl/embedded_files.cpp
  gl/gl_context.cpp
  gl/osmesa_context.cpp
  gl/egl_context.cpp
  gl/gl_program.cpp
  # draw/: what a frame shows and where
  draw/colourmap.cpp
  draw/colour_modes.cpp
  draw/disk_renderer.cpp
  draw/imgui_layer.cpp
  draw/axis_scale.cpp
  draw/plot.cpp
  draw/text_fit.cpp
  draw/plot_draw.cpp
  draw/obs_plots.cpp
  draw/frame_layout.cpp
  draw/renderer.cpp
  draw/figure.cpp
  # output/: frames in memory and their sinks
  output/image.cpp
  output/image_diff.cpp
  output/png_io.cpp
  output/frame_worker.cpp
  output/png_sink.cpp
  output/movie_sink.cpp
  output/gif_palette.cpp
)
target_include_directories(vibrogas_render PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(vibrogas_render
  PUBLIC vibrogas_engine vibrogas_observables Threads::Threads
  PRIVATE vibrogas_fileio
  PRIVATE vibrogas_glad ${CMAKE_DL_LIBS} PkgConfig::PNG PkgConfig::LIBAV PkgConfig::IMGUI vibrogas_warnings)
# app/ compiles `vibrogas render` only when the renderer is built.
target_compile_definitions(vibrogas_render PUBLIC VIBROGAS_HAS_RENDER=1)
# Third-party headers are system headers: our warning flags stay strict for our own code only.
target_include_directories(vibrogas_render SYSTEM PRIVATE ${IMGUI_INCLUDE_DIRS} ${LIBAV_INCLUDE_DIRS} ${OSMESA_INCLUDE_DIRS}
                           ${EGL_INCLUDE_DIRS})
