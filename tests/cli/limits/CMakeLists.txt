# Issue 14: hostile inputs give exit 2 with a located message (docs/reliability.md, "Input
# limits"); every exit-2 message of the broken scenarios and the fuzz corpus names its place.
add_test(NAME cli_limits
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_limits.sh $<TARGET_FILE:hic-sim>
                 ${PROJECT_SOURCE_DIR})
set_tests_properties(cli_limits PROPERTIES LABELS cli TIMEOUT 300)
