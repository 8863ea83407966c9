# The engine: event-driven MD and observables. Pure C++ (and Eigen for fits); no GL, no files, no CLI.
#
# The public line: render/ and app/ include the headers directly in engine/ (world.hpp, world_def.hpp,
# snapshot.hpp, event_records.hpp, counters.hpp, event_observer.hpp, vec2.hpp, rng.hpp, never.hpp,
# assert.hpp) and in engine/kernels/ and engine/observables/. engine/internal/ is the World's own
# machinery (state, event loop, calendar, cell list); nothing outside engine/ includes
# "engine/internal/...", and the test engine_public_line (tests/CMakeLists.txt) fails if something does.
find_package(Eigen3 3.4 REQUIRED NO_MODULE)

add_library(vibrogas_engine STATIC
  rng.cpp
  world_def.cpp
  world.cpp
  internal/initial_state.cpp
  internal/cell_grid.cpp
  internal/event_queue.cpp
  internal/dynamics.cpp
  internal/validation.cpp
  internal/slot_order.cpp
  world_live.cpp
  world_state_io.cpp
)
target_include_directories(vibrogas_engine PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(vibrogas_engine PUBLIC Eigen3::Eigen PRIVATE vibrogas_warnings)
# Contracts (VG_ASSERT, engine/assert.hpp) are checked wherever NDEBUG is off, and in sanitizer
# builds of any type.
if(VIBROGAS_SANITIZE)
  target_compile_definitions(vibrogas_engine PUBLIC VG_ENABLE_ASSERTS)
endif()

# For the unit tests and benchmarks of the internals only: adds engine/ itself as an include
# directory, so they write #include "internal/event_queue.hpp". The public-line check looks for
# "engine/internal/" and for "internal/" outside engine/ and tests/, so this target is the one
# door, and it is only opened in tests/.
add_library(vibrogas_engine_internals INTERFACE)
target_include_directories(vibrogas_engine_internals INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(vibrogas_engine_internals INTERFACE vibrogas_engine)

# Observables (profiles, distributions, fits) live in engine/observables with their own list.
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/observables/CMakeLists.txt)
  add_subdirectory(observables)
endif()
