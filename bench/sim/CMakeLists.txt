# Throughput of the sensor simulation (docs/simulation.md, "Performance", has the figures).
add_executable(bench_sim bench_sim.cpp)
target_link_libraries(bench_sim PRIVATE nf::sim benchmark::benchmark nf::options)

# The real firmware through the FPGA model at the paper's set-up: wall time and heading error
# against the firmware's sigma (docs/simulation.md, "Firmware at model fidelity").
add_executable(firmware_campaign firmware_campaign.cpp)
target_link_libraries(firmware_campaign PRIVATE nf::sim nf::dsp_app nf::options)
