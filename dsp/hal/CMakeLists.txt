# The FPGA driver over the Bus interface (one Bus per platform: the model FPGA, the Verilated FPGA,
# the board's memory-mapped window in mmio_bus.hpp). Register addresses from the generated map.
add_library(nf_dsp_hal STATIC fpga.cpp)
add_library(nf::dsp_hal ALIAS nf_dsp_hal)
target_link_libraries(nf_dsp_hal PUBLIC nf::dsp_math nf::regmap PRIVATE nf::options)
