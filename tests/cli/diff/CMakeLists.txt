# hic-sim diff: exit codes, --json, --tol, --interpolate, error messages.
add_test(NAME cli_diff
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_diff.sh $<TARGET_FILE:hic-sim>
                 ${PROJECT_SOURCE_DIR})
set_tests_properties(cli_diff PROPERTIES LABELS cli TIMEOUT 60)
