# hic-sim plot: SVG and PNG through gnuplot whose content reflects the data.
add_test(NAME cli_plot
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_plot.sh $<TARGET_FILE:hic-sim>
                 ${PROJECT_SOURCE_DIR})
set_tests_properties(cli_plot PROPERTIES LABELS cli TIMEOUT 120)
