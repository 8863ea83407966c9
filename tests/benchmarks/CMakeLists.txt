# Google Benchmark suite (README, Performance). Built with the tests; CTest only smoke-runs it
# (each benchmark briefly, label "smoke"): timings are read by people, never asserted.
find_package(benchmark REQUIRED)
add_executable(vibrogas_benchmarks engine_benchmarks.cpp)
target_link_libraries(vibrogas_benchmarks PRIVATE vibrogas_engine_internals benchmark::benchmark vibrogas_warnings)
add_test(NAME benchmarks_smoke
         COMMAND vibrogas_benchmarks --benchmark_min_time=0.001
                 "--benchmark_filter=BM_(Pair|Collide|EventQueue|WorldVibrated|WorldPeriodicElastic/10000/)")
set_tests_properties(benchmarks_smoke PROPERTIES LABELS smoke TIMEOUT 300)

# The trajectory's cost (README, Trajectories): through the app library, on the default preset.
add_executable(vibrogas_trajectory_benchmarks trajectory_benchmarks.cpp)
target_link_libraries(vibrogas_trajectory_benchmarks PRIVATE vibrogas_app benchmark::benchmark vibrogas_warnings)
target_compile_definitions(vibrogas_trajectory_benchmarks PRIVATE
  VIBROGAS_DEFAULT_PRESET="${PROJECT_SOURCE_DIR}/assets/presets/default.toml")
add_test(NAME trajectory_benchmarks_smoke
         COMMAND vibrogas_trajectory_benchmarks --benchmark_min_time=0.001 "--benchmark_filter=BM_TrajectoryWriter/500/0")
set_tests_properties(trajectory_benchmarks_smoke PROPERTIES LABELS smoke TIMEOUT 300)
# Writing and reading checkpoints (app/checkpoint/): `vibrogas_checkpoint_benchmarks`.
add_executable(vibrogas_checkpoint_benchmarks checkpoint_benchmarks.cpp)
target_link_libraries(vibrogas_checkpoint_benchmarks PRIVATE vibrogas_app benchmark::benchmark vibrogas_warnings)
add_test(NAME checkpoint_benchmarks_smoke
         COMMAND vibrogas_checkpoint_benchmarks --benchmark_min_time=0.001 "--benchmark_filter=/100000")
set_tests_properties(checkpoint_benchmarks_smoke PROPERTIES LABELS smoke TIMEOUT 300)
