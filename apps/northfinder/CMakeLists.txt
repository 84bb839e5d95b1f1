# The northfinder command. Everything but main() is a library so tests and bench can use it.
# The default unit's factory calibration, built into the program (calibration_file.cpp): the JSON
# file is the one source; a change to it configures again.
set(nf_factory_calibration ${PROJECT_SOURCE_DIR}/sim/calibration/factory.json)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${nf_factory_calibration})
file(READ ${nf_factory_calibration} NF_FACTORY_CALIBRATION_JSON)
configure_file(factory_calibration.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/factory_calibration.cpp @ONLY)

add_library(nf_northfinder_core STATIC
  ${CMAKE_CURRENT_BINARY_DIR}/factory_calibration.cpp calibration_file.cpp cmd_calibrate.cpp calibration_runs.cpp
  json_locator.cpp json_file.cpp summary_file.cpp csv_log.cpp gyro_spec_file.cpp
  scenario.cpp scenario_flags.cpp scenario_file.cpp simulated_run.cpp firmware_sim.cpp firmware_report.cpp statistics.cpp montecarlo.cpp montecarlo_shard.cpp
  report.cpp plot.cpp cmd_simulate.cpp cmd_solve.cpp cmd_montecarlo.cpp cmd_allan.cpp)
target_link_libraries(nf_northfinder_core
  PUBLIC nf::sim nf::dsp_app nf::dsp_northfinding nlohmann_json::nlohmann_json CLI11::CLI11 fmt::fmt Threads::Threads
  PRIVATE nf::options)

add_executable(northfinder main.cpp)
target_link_libraries(northfinder PRIVATE nf_northfinder_core nf::options)

# --fidelity rtl: the virtual platform (vp/, configured before this directory) when the RTL is built.
if(TARGET nf::vp_rtl)
  target_sources(nf_northfinder_core PRIVATE rtl_fidelity.cpp)
  target_link_libraries(nf_northfinder_core PRIVATE nf::vp_rtl)
else()
  target_sources(nf_northfinder_core PRIVATE rtl_fidelity_off.cpp)
endif()
