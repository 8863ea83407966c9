cmake_minimum_required(VERSION 3.25)
project(vibrogas VERSION 0.1.0 LANGUAGES CXX C)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(VIBROGAS_WERROR "Treat warnings as errors" ON)
option(VIBROGAS_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(VIBROGAS_BUILD_RENDER "Build the offscreen renderer (OSMesa, libpng, FFmpeg, Dear ImGui)" ON)
option(VIBROGAS_BUILD_TESTS "Build the GoogleTest suite" ON)

include(cmake/Warnings.cmake)
include(cmake/GitRevision.cmake)

enable_testing()

add_subdirectory(engine)
if(VIBROGAS_BUILD_RENDER)
  add_subdirectory(render)
endif()
add_subdirectory(app)
if(VIBROGAS_BUILD_TESTS)
  add_subdirectory(tests)
endif()
