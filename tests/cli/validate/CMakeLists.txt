# hic-sim validate: shipped scenarios pass, broken ones fail with file, pointer and message.
add_test(NAME cli_validate
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_validate.sh $<TARGET_FILE:hic-sim>
                 ${PROJECT_SOURCE_DIR})
set_tests_properties(cli_validate PROPERTIES LABELS cli TIMEOUT 60)
