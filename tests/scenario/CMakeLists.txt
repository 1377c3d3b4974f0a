# Scenario files: the shipped scenarios, the broken ones (broken/*.json with broken/*.expect),
# the embedded schema, and the loader's conversion into scenario::Scenario.
hic_add_gtest(NAME test_scenario_files SOURCES test_scenario_files.cpp LIBS hic_io)
hic_add_gtest(NAME test_scenario_loader SOURCES test_scenario_loader.cpp LIBS hic_io)
hic_add_gtest(NAME test_input_limits SOURCES test_input_limits.cpp LIBS hic_io)
hic_add_gtest(NAME test_schema_defaults SOURCES test_schema_defaults.cpp LIBS hic_io)
