target_link_libraries(hic_expr PUBLIC muparser::muparser hic_scenario)
target_sources(hic_expr PRIVATE
  symbol_table.cpp
  parser_setup.cpp
  parse_error.cpp
  expression.cpp
  multisine.cpp
  signal.cpp
)
