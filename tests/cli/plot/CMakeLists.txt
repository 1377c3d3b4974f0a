# hic-sim plot: SVG and PNG through gnuplot whose content reflects the data.
add_test(NAME cli_plot
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_plot.sh $<TARGET_FILE:hic-sim>
                 ${PROJECT_SOURCE_DIR})
# 30-50 s alone (gnuplot draws every figure three times); 300 s keeps a factor of 5 on a busy machine.
set_tests_properties(cli_plot PROPERTIES LABELS cli TIMEOUT 300)
