vibrogas_add_test(engine_unit_tests
  SOURCES pair_time_test.cpp collision_law_test.cpp wall_law_test.cpp event_queue_test.cpp
          world_def_test.cpp world_test.cpp event_completeness_test.cpp random_definitions_test.cpp
          cell_grid_test.cpp intrusive_lists_test.cpp rng_test.cpp live_parameters_test.cpp
          world_state_io_test.cpp
  LIBS vibrogas_engine_internals
  LABELS unit)

vibrogas_add_test(engine_physics_tests
  SOURCES equilibrium_test.cpp vibrated_test.cpp driven_test.cpp cooling_test.cpp collapse_test.cpp
          gravity_test.cpp sinusoidal_wall_test.cpp
  LIBS vibrogas_engine vibrogas_observables
  LABELS physics)
