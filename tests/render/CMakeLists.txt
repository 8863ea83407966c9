# Renderer tests (label "render"): golden images, pixel orientation and edge geometry, sinks, streaming.
# Goldens: tests/golden/*.png; VIBROGAS_UPDATE_GOLDENS=1 rewrites them (see tests/golden/README.md).
set(RENDER_TEST_DEFS
  VIBROGAS_GOLDEN_DIR="${PROJECT_SOURCE_DIR}/tests/golden"
  VIBROGAS_TEST_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}/output")
file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/output)

vibrogas_add_test(render_image_tests
  SOURCES golden_test.cpp orientation_test.cpp geometry_test.cpp frame_layout_test.cpp panel_axes_test.cpp panel_fit_test.cpp ${PROJECT_SOURCE_DIR}/tests/support/render_fixture.cpp
          lsan_suppressions.cpp
  LIBS vibrogas_render
  LABELS render)
target_compile_definitions(render_image_tests PRIVATE ${RENDER_TEST_DEFS})

# Label "threads": the renderer's threaded code (queue, snapshot stream, frame worker, sinks), which
# scripts/test.sh also runs under ThreadSanitizer (VIBROGAS_TSAN=ON).
vibrogas_add_test(render_sink_tests
  SOURCES movie_sink_test.cpp png_io_test.cpp
  LIBS vibrogas_render PkgConfig::LIBAV
  LABELS render threads)
target_compile_definitions(render_sink_tests PRIVATE ${RENDER_TEST_DEFS})

vibrogas_add_test(render_thread_tests
  SOURCES queue_test.cpp frame_pipeline_test.cpp ${PROJECT_SOURCE_DIR}/tests/support/render_fixture.cpp lsan_suppressions.cpp
  LIBS vibrogas_render
  LABELS render unit threads)
target_compile_definitions(render_thread_tests PRIVATE ${RENDER_TEST_DEFS})

vibrogas_add_test(render_unit_tests
  SOURCES plot_axis_test.cpp axis_scale_test.cpp colour_mode_test.cpp frame_sizes_test.cpp
  LIBS vibrogas_render
  LABELS render unit)

find_package(benchmark QUIET)
if(benchmark_FOUND)
  add_executable(render_benchmark render_benchmark.cpp ${PROJECT_SOURCE_DIR}/tests/support/render_fixture.cpp)
  target_link_libraries(render_benchmark PRIVATE vibrogas_render benchmark::benchmark vibrogas_warnings)
  target_compile_definitions(render_benchmark PRIVATE ${RENDER_TEST_DEFS})
endif()

# `vibrogas render` through the app library (needs the run-file loader).
vibrogas_add_test(render_command_tests
  SOURCES render_command_test.cpp compare_image_test.cpp compare_trajectory_test.cpp ${PROJECT_SOURCE_DIR}/tests/support/render_fixture.cpp
          lsan_suppressions.cpp
  LIBS vibrogas_app PkgConfig::LIBAV
  LABELS render)
target_compile_definitions(render_command_tests PRIVATE ${RENDER_TEST_DEFS})

# The figures of `vibrogas reproduce` on fixed synthetic data against tests/golden/reproduce/.
vibrogas_add_test(reproduce_figure_tests
  SOURCES reproduce_golden_test.cpp ${PROJECT_SOURCE_DIR}/tests/support/render_fixture.cpp lsan_suppressions.cpp
  LIBS vibrogas_app
  LABELS render)
target_compile_definitions(reproduce_figure_tests PRIVATE ${RENDER_TEST_DEFS})

vibrogas_add_test(render_no_osmesa_tests
  SOURCES no_osmesa_test.cpp
  LIBS vibrogas_app
  LABELS render)
target_compile_definitions(render_no_osmesa_tests PRIVATE ${RENDER_TEST_DEFS})
