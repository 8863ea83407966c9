vibrogas_add_test(app_run_file_tests
  SOURCES run_file_test.cpp output_files_test.cpp presets_test.cpp bad_input_test.cpp interruptible_advance_test.cpp
          number_format_test.cpp enum_names_test.cpp resource_limits_test.cpp
  LIBS vibrogas_app
  LABELS unit)

vibrogas_add_test(app_run_command_tests
  SOURCES run_command_test.cpp steady_claims_test.cpp
  LIBS vibrogas_app
  LABELS physics)

# The real executable in child processes: signals, kills, two commands at once.
vibrogas_add_test(app_process_tests
  SOURCES stop_signal_test.cpp output_folder_test.cpp
  LIBS vibrogas_app
  LABELS physics)
target_compile_definitions(app_process_tests PRIVATE VIBROGAS_EXE="$<TARGET_FILE:vibrogas>")
add_dependencies(app_process_tests vibrogas)
