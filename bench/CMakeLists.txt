# Google Benchmark programs and accuracy/performance campaigns.
add_subdirectory(accuracy)
add_subdirectory(firmware)
add_subdirectory(motor)
add_subdirectory(sim)
add_subdirectory(solver)
add_subdirectory(serial)
