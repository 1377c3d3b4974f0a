# Impedance design over environment ranges (docs/design.md): design files, the constraints of
# each candidate, the threaded grid search, the chart, the verification by simulation.
target_link_libraries(hic_impedance_design PUBLIC hic_analysis hic_engine hic_scenario_loader hic_trace hic_sweep
                                                  hic_algebra hic_scenario hic_design)
target_sources(hic_impedance_design PRIVATE
  design_loader.cpp
  environment_cases.cpp
  passivity.cpp
  step_prediction.cpp
  closed_loop_bandwidth.cpp
  candidate_evaluation.cpp
  design_grid.cpp
  design_optimizer.cpp
  nlopt_library.cpp
  contour.cpp
  design_chart.cpp
  design_scenario.cpp
  design_verification.cpp
  design_study.cpp
)
find_package(Threads REQUIRED)
# NLopt's header only: the library is loaded by dlopen when `design` first optimises
# (nlopt_library.h), so that no other command pays for loading it.
target_link_libraries(hic_impedance_design PUBLIC Threads::Threads ${CMAKE_DL_LIBS})
target_include_directories(hic_impedance_design SYSTEM PRIVATE
                           $<TARGET_PROPERTY:NLopt::nlopt,INTERFACE_INCLUDE_DIRECTORIES>)
