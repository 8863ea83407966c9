# The explorer (label "render": it draws with OSMesa). Goldens: tests/golden/explore/*.png;
# VIBROGAS_UPDATE_GOLDENS=1 rewrites them.
file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/output)

vibrogas_add_test(explore_tests
  SOURCES explore_test.cpp explore_compare_test.cpp explore_view_test.cpp explore_input_test.cpp explore_script_test.cpp explore_simulation_test.cpp explore_collapse_test.cpp ../render/lsan_suppressions.cpp
  LIBS vibrogas_app
  LABELS render)
target_compile_definitions(explore_tests PRIVATE
  VIBROGAS_GOLDEN_DIR="${PROJECT_SOURCE_DIR}/tests/golden"
  VIBROGAS_TEST_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}/output")

vibrogas_add_test(explore_unit_tests
  SOURCES action_test.cpp page_input_test.cpp
  LIBS vibrogas_app
  LABELS unit)
if(VIBROGAS_HAS_WINDOW)
  target_sources(explore_unit_tests PRIVATE window_input_test.cpp)
endif()

# The README's example script, end to end through the binary (about 10 s).
add_test(NAME explore_tour_script
  COMMAND vibrogas explore ${PROJECT_SOURCE_DIR}/assets/presets/default.toml
          --script ${PROJECT_SOURCE_DIR}/assets/scripts/tour.explore --out ${CMAKE_CURRENT_BINARY_DIR}/output)
set_tests_properties(explore_tour_script PROPERTIES LABELS render)

# Window mode under Xvfb (tests/explore/window_test.sh); skipped (77) with its reason where no X
# server can start or GLFW is missing; VIBROGAS_REQUIRE_RENDER=1 makes the skip a failure.
add_test(NAME explore_window
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/window_test.sh $<TARGET_FILE:vibrogas>
          ${PROJECT_SOURCE_DIR}/assets/presets/default.toml ${CMAKE_CURRENT_BINARY_DIR}/output/window
          ${VIBROGAS_HAS_WINDOW})
set_tests_properties(explore_window PROPERTIES LABELS render TIMEOUT 300 SKIP_RETURN_CODE 77)
