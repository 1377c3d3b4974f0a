# The engine's contract: runs repeatable on one Simulation, independent across threads, no
# allocation per sample, failures as outcomes, defaults in one place.
hic_add_gtest(NAME test_engine
  SOURCES test_simulation_runs.cpp test_solver_defaults.cpp test_compile.cpp
          ../expr/alloc_counter.cpp
  LIBS hic_engine hic_io Threads::Threads)
