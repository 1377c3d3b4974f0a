# hic-sim analyze: report, verdicts, exit codes, JSON, frequency-response CSV.
add_test(NAME cli_analyze
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_analyze.sh $<TARGET_FILE:hic-sim>
                 ${PROJECT_SOURCE_DIR})
set_tests_properties(cli_analyze PROPERTIES LABELS cli TIMEOUT 60)
