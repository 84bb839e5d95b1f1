# The testbench base shared by every Verilator testbench (nf::tb): run-time options (seed, trace),
# the deterministic random source, the scoreboard, and the Testbench<V> template (testbench.hpp).
# The Verilator run-time itself comes with each block's nf::rtl_<block> library.
add_library(nf_tb STATIC options.cpp scoreboard.cpp)
add_library(nf::tb ALIAS nf_tb)
target_include_directories(nf_tb PUBLIC ${PROJECT_SOURCE_DIR})
target_include_directories(nf_tb SYSTEM PUBLIC ${VERILATOR_ROOT}/include ${VERILATOR_ROOT}/include/vltstd)
target_link_libraries(nf_tb PRIVATE nf::options)
