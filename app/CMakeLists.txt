find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3.11 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(TOMLPP REQUIRED IMPORTED_TARGET tomlplusplus)

configure_file(version.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/app/version.hpp @ONLY)

# Everything but main() is a library so tests can drive the commands.
add_library(vibrogas_app STATIC
  cli_errors.cpp
  bench_command.cpp
  observable_configs.cpp
  run_file.cpp
  render_command.cpp
  run_command.cpp
  output_files.cpp
)
target_include_directories(vibrogas_app PUBLIC ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(vibrogas_app PUBLIC vibrogas_engine vibrogas_observables CLI11::CLI11 nlohmann_json::nlohmann_json
                      PkgConfig::TOMLPP PRIVATE vibrogas_warnings)
if(VIBROGAS_BUILD_RENDER)
  target_link_libraries(vibrogas_app PUBLIC vibrogas_render)
endif()

add_executable(vibrogas main.cpp)
target_link_libraries(vibrogas PRIVATE vibrogas_app vibrogas_warnings)
