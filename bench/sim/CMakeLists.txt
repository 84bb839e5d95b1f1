# Throughput of the sensor simulation (docs/simulation.md, "Performance", has the figures).
add_executable(bench_sim bench_sim.cpp)
target_link_libraries(bench_sim PRIVATE nf::sim benchmark::benchmark nf::options)
