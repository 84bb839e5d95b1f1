# Google Benchmark programs and accuracy/performance campaigns.
add_subdirectory(accuracy)
add_subdirectory(serial)
