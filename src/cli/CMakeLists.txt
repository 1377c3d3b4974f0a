add_executable(hic-sim
  main.cpp
  guarded.cpp
  cmd_validate.cpp
  cmd_check_duality.cpp
  cmd_run.cpp
  cmd_diff.cpp
  cmd_analyze.cpp
  cmd_plot.cpp
  inputs.cpp
  common_options.cpp
  cmd_sweep.cpp
  cmd_design.cpp
)
target_link_libraries(hic-sim PRIVATE hic_core CLI11::CLI11)
install(TARGETS hic-sim RUNTIME DESTINATION bin)
