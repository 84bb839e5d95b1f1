# Google Benchmark of the north-finding library: the solver, dwell reduction, Allan deviation.
# Run from a Release build: cmake --preset bench && cmake --build build/bench --target bench_solver
add_executable(bench_solver bench_solver.cpp)
target_link_libraries(bench_solver PRIVATE nf::dsp_northfinding benchmark::benchmark nf::options)
