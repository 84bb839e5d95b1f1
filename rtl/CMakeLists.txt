# Synthesizable SystemVerilog, one module per file, one folder per block. Each block is registered
# once with nf_rtl_block() (cmake/NfRtl.cmake): Verilated model, lint, Icarus and Yosys checks, and
# its entry in the `resources` report.
nf_add_block_subdirectories()
