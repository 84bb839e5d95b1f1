# The firmware's whole workflow at model fidelity, wall time per run (docs/performance.md).
add_executable(bench_firmware_run bench_firmware_run.cpp)
target_link_libraries(bench_firmware_run PRIVATE nf_northfinder_core benchmark::benchmark nf::options)
