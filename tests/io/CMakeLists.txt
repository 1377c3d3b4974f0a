hic_add_gtest(NAME test_io_trace_writer
  SOURCES test_trace_writer.cpp ${PROJECT_SOURCE_DIR}/tests/expr/alloc_counter.cpp
  LIBS hic_io)
target_include_directories(test_io_trace_writer PRIVATE ${PROJECT_SOURCE_DIR}/tests/expr)

hic_add_gtest(NAME test_io_run_size SOURCES test_run_size.cpp LIBS hic_io)

hic_add_gtest(NAME test_io_shortest_double SOURCES test_shortest_double.cpp LIBS hic_io)
