vibrogas_add_test(fileio_tests
  SOURCES atomic_file_test.cpp
  LIBS vibrogas_fileio
  LABELS unit)
