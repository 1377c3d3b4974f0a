# The plants in closed loop: the arm's inner loop, source breakpoints, contact events, joint
# stops (one joint, the arm, chains), joint friction (closed forms, KDL reduced dynamics, a chain
# in closed loop), a chain's start, the one-DOF ports against closed forms.
hic_add_gtest(NAME test_plants
  SOURCES
    test_arm_inner_loop.cpp
    test_breakpoints.cpp
    test_contact_events.cpp
    test_joint_friction.cpp
    test_chain_joint_friction.cpp
    test_joint_stops.cpp
    test_joint_stop_closed_form.cpp
    test_chain_joint_stops.cpp
    test_chain_start.cpp
    test_port_closed_forms.cpp
    test_chain_columns.cpp
  LIBS hic_engine hic_scenario_loader hic_analysis)
target_include_directories(test_plants PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
