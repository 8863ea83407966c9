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
