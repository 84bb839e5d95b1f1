# Tests of apps/: the input readers, the statistics, and the northfinder command end to end.
nf_add_gtest(test_northfinder_core
  SOURCES json_locator_test.cpp summary_file_test.cpp csv_log_test.cpp statistics_test.cpp scenario_file_test.cpp
          bring_up_test.cpp calibration_file_test.cpp
  LIBS nf_northfinder_core)
target_compile_definitions(test_northfinder_core PRIVATE NF_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/sim/scenarios"
                                                    NF_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

nf_add_gtest(test_northfinder_cli SOURCES northfinder_cli_test.cpp
  LIBS nlohmann_json::nlohmann_json)
target_compile_definitions(test_northfinder_cli PRIVATE NF_NORTHFINDER="$<TARGET_FILE:northfinder>"
                                                   NF_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/sim/scenarios")
add_dependencies(test_northfinder_cli northfinder)

# Every shipped scenario through the real firmware at model fidelity: the exit status says whether
# the run ended as the scenario expects (a heading with its sigma, or the named fault).
file(GLOB nf_scenarios CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/sim/scenarios/*.json)
foreach(scenario IN LISTS nf_scenarios)
  get_filename_component(name ${scenario} NAME_WE)
  add_test(NAME apps.scenario.model.${name}
           COMMAND northfinder simulate --scenario ${scenario} --quiet)
  set_tests_properties(apps.scenario.model.${name} PROPERTIES LABELS "scenario" TIMEOUT 120)
  # Its rtl-fidelity twin at model fidelity (the short-run timing, the faults at their rtl_at_s):
  # what an rtl run of it would go through ends as the scenario expects too.
  add_test(NAME apps.scenario.rtl_timing.${name}
           COMMAND northfinder simulate --scenario ${scenario} --rtl-timing --quiet)
  set_tests_properties(apps.scenario.rtl_timing.${name} PROPERTIES LABELS "scenario" TIMEOUT 120)
endforeach()
