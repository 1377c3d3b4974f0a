# The continuous plants as the integrator and the controller see them: the one-DOF ports and
# the revolute-prismatic arm with its tool, contact modes and joint stops.
target_link_libraries(hic_plants PUBLIC hic_design hic_model hic_expr hic_scenario nlohmann_json::nlohmann_json)
target_sources(hic_plants PRIVATE
  arm_plant.cpp
  chain_description.cpp
  chain_joint_stops.cpp
  joint_friction.cpp
  joint_stops.cpp
  plant_factory.cpp
  plant_registry.cpp
  port_plant.cpp
  serial_chain_plant.cpp
  signal_breakpoints.cpp
)
