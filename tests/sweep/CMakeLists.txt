# hic-sim sweep: determinism across -j, resume after a kill, shards, bad sweep files (CLI), and
# a real Slurm cluster on localhost running the generated job array (slurm_test.sh).
add_test(NAME cli_sweep
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_sweep_cli.sh $<TARGET_FILE:hic-sim>
                 ${PROJECT_SOURCE_DIR})
set_tests_properties(cli_sweep PROPERTIES LABELS cli TIMEOUT 300)
add_test(NAME sweep_slurm
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/slurm_test.sh $<TARGET_FILE:hic-sim>
                 ${PROJECT_SOURCE_DIR})
set_tests_properties(sweep_slurm PROPERTIES LABELS slurm TIMEOUT 240 RUN_SERIAL TRUE SKIP_RETURN_CODE 77)
hic_add_gtest(NAME test_sweep_lib SOURCES test_sweep_lib.cpp LIBS hic_sweep)
hic_add_gtest(NAME test_sweep_limits SOURCES test_sweep_limits.cpp LIBS hic_sweep)
add_test(NAME cli_sweep_hostile
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_sweep_hostile.sh $<TARGET_FILE:hic-sim>
                 ${PROJECT_SOURCE_DIR})
set_tests_properties(cli_sweep_hostile PROPERTIES LABELS cli TIMEOUT 120)
