# hic-sim run: exit codes 0, 1, 2, 3, 130 and 143, FILE.incomplete, output paths that are not
# regular files, the size limits, stale temporary files; traces read from pipes and stdin.
add_test(NAME cli_run
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_run.sh $<TARGET_FILE:hic-sim>
                 ${PROJECT_SOURCE_DIR})
set_tests_properties(cli_run PROPERTIES LABELS cli TIMEOUT 300)
