find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3.11 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(TOMLPP REQUIRED IMPORTED_TARGET tomlplusplus)

# The revision is read at every build, not at configure time (cmake/GitRevision.cmake).
set(VIBROGAS_VERSION_HEADER ${CMAKE_CURRENT_BINARY_DIR}/generated/app/version.hpp)
add_custom_target(vibrogas_version
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DINPUT=${CMAKE_CURRENT_SOURCE_DIR}/version.hpp.in
          -DOUTPUT=${VIBROGAS_VERSION_HEADER} -DPROJECT_VERSION=${PROJECT_VERSION}
          -P ${PROJECT_SOURCE_DIR}/cmake/GitRevision.cmake
  BYPRODUCTS ${VIBROGAS_VERSION_HEADER}
  COMMENT "Reading the git revision")

# Everything but main() is a library so tests can drive the commands.
add_library(vibrogas_app STATIC
  cli_errors.cpp
  interruptible_advance.cpp
  make_world.cpp
  number_format.cpp
  observable_configs.cpp
  output_files.cpp
  resource_limits.cpp
  folder_lock.cpp
  stop_signal.cpp
  run_file/checks.cpp
  run_file/control.cpp
  run_file/json.cpp
  run_file/overrides.cpp
  run_file/run_file.cpp
  run_file/toml_reader.cpp
  run_file/world.cpp
  run/command.cpp
  run/flags.cpp
  run/manifest.cpp
  run/progress.cpp
  run/summary.cpp
  run/times.cpp
  run/warnings.cpp
  render/command.cpp
  render/staged_folder.cpp
  bench/command.cpp
)
target_include_directories(vibrogas_app PUBLIC ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/generated)
add_dependencies(vibrogas_app vibrogas_version)
target_link_libraries(vibrogas_app PUBLIC vibrogas_engine vibrogas_observables vibrogas_fileio CLI11::CLI11 nlohmann_json::nlohmann_json
                      PkgConfig::TOMLPP PRIVATE vibrogas_warnings)
if(VIBROGAS_BUILD_RENDER)
  target_sources(vibrogas_app PRIVATE render/live_observables.cpp)
  target_link_libraries(vibrogas_app PUBLIC vibrogas_render)
endif()

add_executable(vibrogas main.cpp)
target_link_libraries(vibrogas PRIVATE vibrogas_app vibrogas_warnings)
