# Bit-accurate reference models of the FPGA blocks (nf::ref): the specification the RTL and the
# HLS kernels must match bit for bit. C++ standard library only.
add_library(nf_refmodel STATIC
  encoder/encoder_interp.cpp
  motor/pwm.cpp
  serial/fifo.cpp
  serial/frame_asm.cpp
  serial/uart_rx.cpp
  serial/uart_tx.cpp
  top/frame_fifo.cpp
)
add_library(nf::refmodel ALIAS nf_refmodel)
target_include_directories(nf_refmodel PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(nf_refmodel PRIVATE nf::options)
