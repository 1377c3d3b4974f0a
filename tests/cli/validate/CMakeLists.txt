# hic-sim validate: shipped scenarios pass, broken ones fail with file, pointer and message.
add_test(NAME cli_validate
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_validate.sh $<TARGET_FILE:hic-sim>
                 ${PROJECT_SOURCE_DIR})
# 14 s alone; it timed out at 60 s with both cores busy with builds.
set_tests_properties(cli_validate PROPERTIES LABELS cli TIMEOUT 180)
