hic_add_gtest(NAME test_impedance_design
  SOURCES test_passivity.cpp test_design_loader.cpp test_design_grid.cpp test_design_references.cpp
          test_closed_loop_bandwidth.cpp test_design_optimizer.cpp
  LIBS hic_impedance_design)
# hic-sim design: the shipped design files, exit codes, outputs, bad files.
add_test(NAME cli_design
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_design_cli.sh $<TARGET_FILE:hic-sim>
                 ${PROJECT_SOURCE_DIR})
set_tests_properties(cli_design PROPERTIES LABELS cli TIMEOUT 300)
