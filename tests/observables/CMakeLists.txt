vibrogas_add_test(observables_unit_tests
  SOURCES histogram_test.cpp eos_test.cpp profiles_test.cpp
  LIBS vibrogas_observables
  LABELS unit)
