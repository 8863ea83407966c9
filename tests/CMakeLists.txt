find_package(GTest REQUIRED)
include(GoogleTest)

# vibrogas_add_test(NAME SOURCES... LIBS libs... LABELS labels...)
# Every test executable is one CTest-discovered GoogleTest binary; LABELS select subsets
# (unit = fast kernel tests, physics = longer statistical runs, render = needs OSMesa).
function(vibrogas_add_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest GTest::gtest_main vibrogas_warnings)
  # One label joining the list ("render;unit" -> "render-unit"): CMake 3.25 passes the discovery
  # properties through a command line that splits lists, so a list became LABELS render and a stray
  # property "unit". ctest -L takes a regular expression, so -L unit and -L render both still match.
  string(REPLACE ";" "-" labels "${T_LABELS}")
  gtest_discover_tests(${name} PROPERTIES LABELS "${labels}" DISCOVERY_TIMEOUT 60
                       WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
endfunction()

add_subdirectory(engine)
add_subdirectory(fileio)
add_subdirectory(benchmarks)
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/observables/CMakeLists.txt)
  add_subdirectory(observables)
endif()
if(VIBROGAS_BUILD_RENDER AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/render/CMakeLists.txt)
  add_subdirectory(render)
endif()
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/app/CMakeLists.txt)
  add_subdirectory(app)
endif()
if(VIBROGAS_BUILD_RENDER)
  add_subdirectory(explore)
  add_subdirectory(browser)
endif()

# scripts/install-deps.sh waits for (and names) a process holding the package manager's lock.
find_program(BASH_EXECUTABLE bash)
if(BASH_EXECUTABLE)
  add_test(NAME install_deps_waits_for_the_dpkg_lock
           COMMAND ${BASH_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/scripts/install_deps_lock_test.sh)
  set_tests_properties(install_deps_waits_for_the_dpkg_lock PROPERTIES LABELS unit)
endif()

# The committed .clang-format is the code's layout: a test fails when a file strays from it
# (fix with `clang-format -i FILE`). Debian 12's clang-format 14 is the reference version.
find_program(CLANG_FORMAT_EXECUTABLE NAMES clang-format-14 clang-format)
if(CLANG_FORMAT_EXECUTABLE)
  file(GLOB_RECURSE VIBROGAS_FORMATTED CONFIGURE_DEPENDS
       ${PROJECT_SOURCE_DIR}/engine/*.cpp ${PROJECT_SOURCE_DIR}/engine/*.hpp
       ${PROJECT_SOURCE_DIR}/render/*.cpp ${PROJECT_SOURCE_DIR}/render/*.hpp
       ${PROJECT_SOURCE_DIR}/fileio/*.cpp ${PROJECT_SOURCE_DIR}/fileio/*.hpp
       ${PROJECT_SOURCE_DIR}/app/*.cpp ${PROJECT_SOURCE_DIR}/app/*.hpp
       ${PROJECT_SOURCE_DIR}/tests/*.cpp ${PROJECT_SOURCE_DIR}/tests/*.hpp)
  add_test(NAME format_check COMMAND ${CLANG_FORMAT_EXECUTABLE} --dry-run --Werror ${VIBROGAS_FORMATTED})
  set_tests_properties(format_check PROPERTIES LABELS unit)
endif()

# Nothing outside engine/ includes engine/internal/ (cmake/CheckEnginePublicLine.cmake has the rule);
# the second feeds the check a tree that breaks the rule and expects the breaches named.
add_test(NAME engine_public_line COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR} -P
                                         ${PROJECT_SOURCE_DIR}/cmake/CheckEnginePublicLine.cmake)
set(public_line_breach ${CMAKE_CURRENT_BINARY_DIR}/public_line_breach)
file(WRITE ${public_line_breach}/app/breach.cpp "#include \"engine/internal/world_state.hpp\"\n")
file(WRITE ${public_line_breach}/render/breach.cpp "#include \"internal/event_queue.hpp\"\n")
file(WRITE ${public_line_breach}/engine/world.cpp "#include \"engine/internal/world_state.hpp\"\n")
add_test(NAME engine_public_line_catches_a_breach COMMAND ${CMAKE_COMMAND} -DROOT=${public_line_breach} -P
                                                          ${PROJECT_SOURCE_DIR}/cmake/CheckEnginePublicLine.cmake)
# Both outside files are named, the engine's own include is not.
set_tests_properties(engine_public_line_catches_a_breach PROPERTIES
  PASS_REGULAR_EXPRESSION "app/breach.cpp: #include.*render/breach.cpp: #include"
  FAIL_REGULAR_EXPRESSION "engine/world.cpp")
set_tests_properties(engine_public_line engine_public_line_catches_a_breach PROPERTIES LABELS unit)

# The README's Layout section names every folder of the tree (top level and one level down).
add_test(NAME readme_layout COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -P
                                    ${PROJECT_SOURCE_DIR}/cmake/CheckReadmeLayout.cmake)
# ...and the check can fail: the same tree against a README whose Layout lacks engine/internal/.
file(READ ${PROJECT_SOURCE_DIR}/README.md readme_text)
string(REPLACE "engine/internal/" "engine/(left out)/" readme_text "${readme_text}")
set(readme_breach ${CMAKE_CURRENT_BINARY_DIR}/readme_layout_breach.md)
file(WRITE ${readme_breach} "${readme_text}")
add_test(NAME readme_layout_catches_a_missing_folder
         COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DREADME=${readme_breach} -P
                 ${PROJECT_SOURCE_DIR}/cmake/CheckReadmeLayout.cmake)
set_tests_properties(readme_layout_catches_a_missing_folder PROPERTIES
                     PASS_REGULAR_EXPRESSION "does not mention: engine/internal/")
set_tests_properties(readme_layout readme_layout_catches_a_missing_folder PROPERTIES LABELS unit)
