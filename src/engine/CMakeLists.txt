# The engine: the sample loop, the stage machine and guards, the integrators.
# SUNDIALS is linked statically (Debian ships the PIC archives): two shared libraries fewer for
# the dynamic loader at every start (docs/performance.md, "Start-up").
target_link_libraries(hic_engine PUBLIC hic_plants hic_control hic_expr hic_scenario
                      SUNDIALS::cvode_static SUNDIALS::arkode_static SUNDIALS::nvecserial_static
                      SUNDIALS::sunmatrixdense_static SUNDIALS::sunlinsoldense_static
                      SUNDIALS::sunnonlinsolfixedpoint_static)
target_sources(hic_engine PRIVATE
  integrators/arkode_integrator.cpp
  integrators/cvode_integrator.cpp
  integrators/sundials_callbacks.cpp
  integrators/dopri5_integrator.cpp
  integrators/exact_zoh_integrator.cpp
  integrators/rk4_integrator.cpp
  root_search.cpp
  integrators/integrator_factory.cpp
  guard.cpp
  outcome.cpp
  simulation.cpp
  compile.cpp
  controller.cpp
  hic_controller.cpp
  actuation_delay.cpp
  joint_space_controller.cpp
  run_data.cpp
  stage_metrics.cpp
  stage_machine.cpp
)
