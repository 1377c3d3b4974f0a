hic_add_gtest(NAME test_expr_expression
  SOURCES test_symbol_table.cpp test_expression.cpp test_expression_errors.cpp alloc_counter.cpp
  LIBS hic_expr)
hic_add_gtest(NAME test_expr_signal
  SOURCES test_signal.cpp test_multisine.cpp alloc_counter.cpp
  LIBS hic_expr)
