# libFuzzer targets (VIBROGAS_FUZZ=ON; needs clang's -fsanitize=fuzzer, Debian: clang, libclang-rt-14-dev).
# The trajectory reader is built here from its own sources with the fuzzer's instrumentation and
# AddressSanitizer + UndefinedBehaviorSanitizer. Debian's libhdf5 is not instrumented: the fuzzer
# sees coverage of vibrogas' code only, and a crash inside HDF5 shows as one.
find_package(HDF5 REQUIRED COMPONENTS C)
find_package(nlohmann_json 3.11 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(TOMLPP REQUIRED IMPORTED_TARGET tomlplusplus)

add_executable(trajectory_fuzz
  trajectory_fuzz.cpp
  ${PROJECT_SOURCE_DIR}/app/trajectory/h5.cpp
  ${PROJECT_SOURCE_DIR}/app/trajectory/trajectory_reader.cpp)
target_include_directories(trajectory_fuzz PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_options(trajectory_fuzz PRIVATE -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined -g)
target_link_options(trajectory_fuzz PRIVATE -fsanitize=fuzzer,address,undefined)
target_link_libraries(trajectory_fuzz PRIVATE HDF5::HDF5 nlohmann_json::nlohmann_json PkgConfig::TOMLPP vibrogas_warnings)
