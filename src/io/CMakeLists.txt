target_link_libraries(hic_io PUBLIC hic_scenario hic_algebra nlohmann_json::nlohmann_json valijson)
target_sources(hic_io PRIVATE
  placeholder_io.cpp
)
