# hic-sim run: exit codes 0, 1, 2, 3, 130 and 143, FILE.incomplete, output paths that are not
# regular files, the size limits, stale temporary files; traces read from pipes and stdin.
add_test(NAME cli_run
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_run.sh $<TARGET_FILE:hic-sim>
                 ${PROJECT_SOURCE_DIR})
set_tests_properties(cli_run PROPERTIES LABELS cli TIMEOUT 300)

# hic-sim run of a URDF scenario opens the URDF once (strace; skipped without it).
add_test(NAME cli_run_urdf_read_once
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_urdf_read_once.sh $<TARGET_FILE:hic-sim>
                 ${PROJECT_SOURCE_DIR})
set_tests_properties(cli_run_urdf_read_once PROPERTIES LABELS cli TIMEOUT 120
                     SKIP_RETURN_CODE 77)

# hic-sim run -o X.npy: the CSV's columns and rows bit for bit, read with numpy.
add_test(NAME cli_run_npy_trace
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_npy_trace.sh $<TARGET_FILE:hic-sim>
                 ${PROJECT_SOURCE_DIR})
set_tests_properties(cli_run_npy_trace PROPERTIES LABELS cli TIMEOUT 120)
