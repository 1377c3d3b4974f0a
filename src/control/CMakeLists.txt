# The controllers: the HIC outer-loop laws (eqs. 17, 23) and the joint-space controllers
# (VSMFC, computed torque) with their reference models and bounds.
target_link_libraries(hic_control PUBLIC hic_design hic_model hic_expr hic_scenario)
target_sources(hic_control PRIVATE
  axis_law.cpp
  computed_torque_controller.cpp
  discrete_filter.cpp
  joint_bounds.cpp
  joint_law.cpp
  joint_tracking.cpp
  reaching_condition.cpp
  reference_model.cpp
  vsmfc_controller.cpp
)
