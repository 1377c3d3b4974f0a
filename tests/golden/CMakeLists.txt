# Golden traces (docs/golden-traces.md): one test per shipped scenario, an inventory test,
# and tests that a small physical change is caught.
set(golden_out ${PROJECT_BINARY_DIR}/golden)
add_test(NAME golden_inventory
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/inventory.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(golden_inventory PROPERTIES LABELS golden)

file(GLOB scenario_files CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/scenarios/*.json)
foreach(scenario ${scenario_files})
  get_filename_component(name ${scenario} NAME_WE)
  add_test(NAME golden_${name}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/golden.sh $<TARGET_FILE:hic-sim>
                   ${PROJECT_SOURCE_DIR} ${golden_out} ${name})
  set_tests_properties(golden_${name} PROPERTIES LABELS golden TIMEOUT 300)
endforeach()

# The suite must fail when the physics changes: 2 % more environment damping in Fig. 5, and
# a 2 % stiffer wall in the peg-in-the-hole task.
add_test(NAME golden_catches_fig5_damping_change
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/golden.sh $<TARGET_FILE:hic-sim>
                 ${PROJECT_SOURCE_DIR} ${golden_out}/changed fig5_resistive_position
                 --param Be=5.1 --expect-different)
add_test(NAME golden_catches_peg_wall_change
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/golden.sh $<TARGET_FILE:hic-sim>
                 ${PROJECT_SOURCE_DIR} ${golden_out}/changed peg_in_hole
                 --param Kw=102000 --expect-different)
set_tests_properties(golden_catches_fig5_damping_change golden_catches_peg_wall_change
                     PROPERTIES LABELS golden TIMEOUT 300)

# The RP arm read from models/rp_arm.urdf through the serial_chain plant gives the hand-derived
# arm's peg-in-the-hole trace within the golden tolerances (docs/serial-chain.md).
add_test(NAME golden_peg_in_hole_urdf_same_as_hand_derived
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/same_as.sh $<TARGET_FILE:hic-sim>
                 ${PROJECT_SOURCE_DIR} ${golden_out}/same_as peg_in_hole_urdf peg_in_hole)
set_tests_properties(golden_peg_in_hole_urdf_same_as_hand_derived PROPERTIES LABELS golden
                     TIMEOUT 300)

# The table of puma_table_line given as a frictionless half_space in "contacts" (the 3-D point
# contact, docs/contact-3d.md) gives the table's trace within the golden tolerances.
add_test(NAME golden_puma_table_as_half_space_same_as_table
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/same_as.sh $<TARGET_FILE:hic-sim>
                 ${PROJECT_SOURCE_DIR} ${golden_out}/same_as
                 ${CMAKE_CURRENT_SOURCE_DIR}/puma_table_as_half_space.json puma_table_line)
set_tests_properties(golden_puma_table_as_half_space_same_as_table PROPERTIES LABELS golden
                     TIMEOUT 300)
