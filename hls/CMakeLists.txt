# HLS C++ kernels (vendor flow: Vitis HLS, xc7a35t, 10 ns) and the portable integer types they use.
# On the host every kernel builds with hls/include/ types and runs its C-simulation test in CTest
# (label hls); under the vendor tool the same sources build with ap_int (see docs/fpga-flow.md).

add_library(nf_hls_types INTERFACE)
add_library(nf::hls_types ALIAS nf_hls_types)
target_include_directories(nf_hls_types INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)

# One folder per kernel; on the host a kernel is its C-simulation test, so only with the tests
# (the bench and fuzz presets build none).
if(NF_BUILD_TESTS)
  nf_add_block_subdirectories()
endif()
