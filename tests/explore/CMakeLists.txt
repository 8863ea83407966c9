# The explorer (label "render": it draws with OSMesa). Goldens: tests/golden/explore/*.png;
# VIBROGAS_UPDATE_GOLDENS=1 rewrites them.
file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/output)

vibrogas_add_test(explore_tests
  SOURCES explore_test.cpp explore_script_test.cpp explore_simulation_test.cpp ../render/lsan_suppressions.cpp
  LIBS vibrogas_app
  LABELS render)
target_compile_definitions(explore_tests PRIVATE
  VIBROGAS_GOLDEN_DIR="${PROJECT_SOURCE_DIR}/tests/golden"
  VIBROGAS_TEST_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}/output")

vibrogas_add_test(explore_unit_tests
  SOURCES action_test.cpp
  LIBS vibrogas_app
  LABELS unit)

# The README's example script, end to end through the binary (about 10 s).
add_test(NAME explore_tour_script
  COMMAND vibrogas explore ${PROJECT_SOURCE_DIR}/assets/presets/default.toml
          --script ${PROJECT_SOURCE_DIR}/assets/scripts/tour.explore --out ${CMAKE_CURRENT_BINARY_DIR}/output)
set_tests_properties(explore_tour_script PROPERTIES LABELS render)
