# The engine: the sample loop, the stage machine and guards, the integrators.
target_link_libraries(hic_engine PUBLIC hic_plants hic_control hic_expr hic_scenario
                      SUNDIALS::cvode_shared SUNDIALS::arkode_shared SUNDIALS::nvecserial_shared
                      SUNDIALS::sunmatrixdense_shared SUNDIALS::sunlinsoldense_shared
                      SUNDIALS::sunnonlinsolfixedpoint_shared)
target_sources(hic_engine PRIVATE
  arkode_integrator.cpp
  cvode_integrator.cpp
  sundials_callbacks.cpp
  dopri5_integrator.cpp
  exact_zoh_integrator.cpp
  integrator_factory.cpp
  guard.cpp
  outcome.cpp
  simulation.cpp
  compile.cpp
  run_data.cpp
  stage_metrics.cpp
  stage_machine.cpp
)
