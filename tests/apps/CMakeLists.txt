# Tests of apps/: the input readers, the statistics, and the northfinder command end to end.
nf_add_gtest(test_northfinder_core
  SOURCES json_locator_test.cpp summary_file_test.cpp csv_log_test.cpp statistics_test.cpp scenario_file_test.cpp
  LIBS nf_northfinder_core)
target_compile_definitions(test_northfinder_core PRIVATE NF_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/sim/scenarios")

nf_add_gtest(test_northfinder_cli SOURCES northfinder_cli_test.cpp
  LIBS nlohmann_json::nlohmann_json)
target_compile_definitions(test_northfinder_cli PRIVATE NF_NORTHFINDER="$<TARGET_FILE:northfinder>")
add_dependencies(test_northfinder_cli northfinder)
