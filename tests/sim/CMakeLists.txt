# The simulation engine against closed forms, the duality table, guards and the peg task.
hic_add_gtest(NAME test_sim
  SOURCES
    test_arm_inner_loop.cpp
    test_breakpoints.cpp
    test_contact_events.cpp
    test_determinism.cpp
    test_discrete_filter.cpp
    test_duality_steady_state.cpp
    test_guards_outcomes.cpp
    test_joint_stops.cpp
    test_joint_stop_closed_form.cpp
    test_chain_joint_stops.cpp
    test_chain_start.cpp
    test_notch.cpp
    test_peg_in_hole.cpp
    test_port_closed_forms.cpp
  LIBS hic_engine hic_io)

# The integration methods (docs/simulation.md, "Integration methods"): each on its own against
# closed forms, and every scheme against CVODE at tight tolerances on the shipped scenarios.
hic_add_gtest(NAME test_integrators
  SOURCES
    test_integrators_smd.cpp
    test_exact_zoh.cpp
    test_erk_events.cpp
    test_scheme_agreement.cpp
  LIBS hic_engine hic_io)

# The per-stage metrics accumulator, on its own (hand-computed values).
hic_add_gtest(NAME test_stage_metrics SOURCES test_stage_metrics.cpp LIBS hic_engine)
