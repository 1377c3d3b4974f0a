target_link_libraries(hic_scenario PUBLIC hic_algebra)
target_sources(hic_scenario PRIVATE
  symbols.cpp
)
