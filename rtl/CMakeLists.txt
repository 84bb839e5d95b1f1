# Synthesizable SystemVerilog, one module per file, one folder per block. Each block is registered
# once with nf_rtl_block() (cmake/NfRtl.cmake): Verilated model, lint, Icarus and Yosys checks, and
# its entry in the `resources` report.
add_subdirectory(encoder)
add_subdirectory(motor)
add_subdirectory(serial)
add_subdirectory(top)
