# The firmware's whole workflow at model fidelity, wall time per run (docs/performance.md).
add_executable(bench_firmware_run bench_firmware_run.cpp)
target_link_libraries(bench_firmware_run PRIVATE nf_northfinder_core benchmark::benchmark nf::options)
# The model-fidelity distribution an rtl-fidelity run is compared against (docs/vp.md).
add_executable(fidelity_consistency fidelity_consistency.cpp)
target_link_libraries(fidelity_consistency PRIVATE nf_northfinder_core nf::options)
# The installation calibration's campaign: perfect, uncalibrated and calibrated units (docs/accuracy.md).
add_executable(calibration_campaign calibration_campaign.cpp)
target_link_libraries(calibration_campaign PRIVATE nf_northfinder_core nf::options Threads::Threads)
