# hic-sim analyze: report, verdicts, exit codes, JSON, frequency-response CSV.
add_test(NAME cli_analyze
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_analyze.sh $<TARGET_FILE:hic-sim>
                 ${PROJECT_SOURCE_DIR})
set_tests_properties(cli_analyze PROPERTIES LABELS cli TIMEOUT 60)
# Verdicts of issue 11: marginal stability, joint-space controllers, coefficient order (scipy).
add_test(NAME cli_analyze_verdicts
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_analyze_verdicts.sh $<TARGET_FILE:hic-sim>
                 ${PROJECT_SOURCE_DIR})
set_tests_properties(cli_analyze_verdicts PROPERTIES LABELS cli TIMEOUT 120)
# docs/trace-format.md documents every trace column and contact code (issue 11, item 12).
add_test(NAME cli_trace_columns_documented
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_trace_columns_documented.sh
                 $<TARGET_FILE:hic-sim> ${PROJECT_SOURCE_DIR})
set_tests_properties(cli_trace_columns_documented PROPERTIES LABELS cli TIMEOUT 180)
