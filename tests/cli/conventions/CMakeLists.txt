# Conventions every subcommand shares: usage, '-', --version/-q/-v, --param expressions,
# check-duality's sampled-data options, the run summary's stage metrics.
add_test(NAME cli_conventions
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_conventions.sh $<TARGET_FILE:hic-sim>
                 ${PROJECT_SOURCE_DIR})
set_tests_properties(cli_conventions PROPERTIES LABELS cli TIMEOUT 300)
