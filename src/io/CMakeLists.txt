target_link_libraries(hic_io PUBLIC hic_scenario hic_algebra hic_expr hic_engine hic_model nlohmann_json::nlohmann_json valijson)
# Build only: the headers are compiled into shortest_double.cpp, nothing to export.
target_link_libraries(hic_io PRIVATE $<BUILD_INTERFACE:fmt::fmt-header-only>)
target_sources(hic_io PRIVATE
  trace_reader.cpp
  trace_writer.cpp
  shortest_double.cpp
  npy_header.cpp
  run_size.cpp
  parameter_overrides.cpp
  run_report.cpp
  builtin_scenarios.cpp
  json_document.cpp
  json_fields.cpp
  schema_validator.cpp
  scenario_loader.cpp
  scenario_loader_values.cpp
  scenario_loader_plant.cpp
  scenario_loader_contacts.cpp
  scenario_loader_joint_stops.cpp
  scenario_loader_stages.cpp
  scenario_loader_joint_controller.cpp
)

# The scenario schema is embedded in the program (io/schema_validator.cpp) so that hic-sim
# validates from any directory; CMake re-configures when the schema changes.
set(HIC_SCENARIO_SCHEMA ${PROJECT_SOURCE_DIR}/schemas/scenario.schema.json)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${HIC_SCENARIO_SCHEMA})
file(READ ${HIC_SCENARIO_SCHEMA} HIC_SCENARIO_SCHEMA_TEXT)
configure_file(scenario_schema_text.h.in
               ${CMAKE_CURRENT_BINARY_DIR}/generated/io/scenario_schema_text.h @ONLY)
target_include_directories(hic_io PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)

# The built-in default scenario (`hic-sim run` with no file) is embedded the same way.
set(HIC_DEFAULT_SCENARIO ${PROJECT_SOURCE_DIR}/scenarios/peg_in_hole.json)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${HIC_DEFAULT_SCENARIO})
file(READ ${HIC_DEFAULT_SCENARIO} HIC_DEFAULT_SCENARIO_TEXT)
configure_file(builtin_scenario_text.h.in
               ${CMAKE_CURRENT_BINARY_DIR}/generated/io/builtin_scenario_text.h @ONLY)

# GCC 12 under AddressSanitizer (scripts/sanitize.sh) reports -Wmaybe-uninitialized inside
# libstdc++'s <regex>, which valijson uses for the schema's patterns: a false positive in a
# third-party header (issue 14). Silenced for this one file in that build only; our code keeps
# -Werror everywhere else. (docs/reliability.md, "Sanitizers")
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_FLAGS MATCHES "-fsanitize=[a-z,]*address")
  # Source properties are scoped to the directory that creates the target (src/), hence
  # TARGET_DIRECTORY.
  set_source_files_properties(schema_validator.cpp TARGET_DIRECTORY hic_io PROPERTIES
                              COMPILE_OPTIONS -Wno-maybe-uninitialized)
endif()
