# The northfinder command. Everything but main() is a library so tests and bench can use it.
add_library(nf_northfinder_core STATIC
  json_locator.cpp json_file.cpp summary_file.cpp csv_log.cpp gyro_spec_file.cpp
  scenario.cpp scenario_flags.cpp scenario_file.cpp simulated_run.cpp firmware_sim.cpp firmware_report.cpp statistics.cpp montecarlo.cpp
  report.cpp plot.cpp cmd_simulate.cpp cmd_solve.cpp cmd_montecarlo.cpp cmd_allan.cpp)
target_link_libraries(nf_northfinder_core
  PUBLIC nf::sim nf::dsp_app nf::dsp_northfinding nlohmann_json::nlohmann_json CLI11::CLI11 fmt::fmt Threads::Threads
  PRIVATE nf::options)

add_executable(northfinder main.cpp)
target_link_libraries(northfinder PRIVATE nf_northfinder_core nf::options)

# --fidelity rtl: the virtual platform (testbench/vp, configured later) adds rtl_fidelity.cpp and
# links itself in; a build without it (NF_BUILD_RTL or NF_BUILD_TESTS off) says so.
if(NOT (NF_BUILD_RTL AND NF_BUILD_TESTS))
  target_sources(nf_northfinder_core PRIVATE rtl_fidelity_off.cpp)
endif()
