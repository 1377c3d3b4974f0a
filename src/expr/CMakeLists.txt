target_link_libraries(hic_expr PUBLIC muparser::muparser)
target_sources(hic_expr PRIVATE
  placeholder_expr.cpp
)
