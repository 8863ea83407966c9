vibrogas_add_test(app_run_file_tests
  SOURCES run_file_test.cpp output_files_test.cpp presets_test.cpp bad_input_test.cpp interruptible_advance_test.cpp
          number_format_test.cpp enum_names_test.cpp
  LIBS vibrogas_app
  LABELS unit)

vibrogas_add_test(app_run_command_tests
  SOURCES run_command_test.cpp
  LIBS vibrogas_app
  LABELS physics)

vibrogas_add_test(app_trajectory_tests
  SOURCES trajectory_test.cpp
  LIBS vibrogas_app
  LABELS unit)
