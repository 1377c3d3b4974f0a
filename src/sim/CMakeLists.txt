target_link_libraries(hic_sim PUBLIC hic_algebra hic_model hic_expr hic_scenario
                      SUNDIALS::cvode_shared SUNDIALS::nvecserial_shared
                      SUNDIALS::sunmatrixdense_shared SUNDIALS::sunlinsoldense_shared
                      SUNDIALS::sunnonlinsolfixedpoint_shared)
target_sources(hic_sim PRIVATE
  arm_plant.cpp
  computed_torque_controller.cpp
  joint_bounds.cpp
  joint_controller.cpp
  joint_stops.cpp
  joint_tracking.cpp
  reaching_condition.cpp
  reference_model.cpp
  vsmfc_controller.cpp
  axis_law.cpp
  cvode_integrator.cpp
  discrete_filter.cpp
  environment_split.cpp
  guard.cpp
  outcome.cpp
  plant_factory.cpp
  port_plant.cpp
  signal_breakpoints.cpp
  simulation.cpp
  stage_machine.cpp
  zrem_realization.cpp
)
