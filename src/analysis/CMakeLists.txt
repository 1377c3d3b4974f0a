target_link_libraries(hic_analysis PUBLIC hic_algebra hic_scenario hic_io)
target_sources(hic_analysis PRIVATE
  trace_diff.cpp
  diff_report_format.cpp
)
