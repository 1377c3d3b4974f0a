# hic-sim check-duality: both forms, every exit code, --json fields and values.
add_test(NAME cli_check_duality
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_check_duality.sh $<TARGET_FILE:hic-sim>
                 ${PROJECT_SOURCE_DIR})
set_tests_properties(cli_check_duality PROPERTIES LABELS cli TIMEOUT 60)
# run performs the same checks first (issue 11, item 2).
add_test(NAME cli_run_design_checks
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_run_design_checks.sh $<TARGET_FILE:hic-sim>
                 ${PROJECT_SOURCE_DIR})
set_tests_properties(cli_run_design_checks PROPERTIES LABELS cli TIMEOUT 120)
