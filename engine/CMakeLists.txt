# The engine: event-driven MD and observables. Pure C++ (and Eigen for fits); no GL, no files, no CLI.
find_package(Eigen3 3.4 REQUIRED NO_MODULE)

add_library(vibrogas_engine STATIC
  rng.cpp
  world_def.cpp
  initial_state.cpp
  cell_grid.cpp
  event_queue.cpp
  dynamics.cpp
  validation.cpp
  slot_order.cpp
  world.cpp
  world_live.cpp
)
target_include_directories(vibrogas_engine PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(vibrogas_engine PUBLIC Eigen3::Eigen PRIVATE vibrogas_warnings)

# Observables (profiles, distributions, fits) live in engine/observables with their own list.
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/observables/CMakeLists.txt)
  add_subdirectory(observables)
endif()
