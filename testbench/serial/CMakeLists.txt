# The serial blocks: RTL against the refmodel, every output every cycle (docs/protocols.md).
# tb_uart_rx: directed cases and 7e5 random bytes, about 5e8 cycles (~60 s here).
nf_rtl_testbench(tb_uart_rx BLOCK uart_rx SOURCES tb_uart_rx.cpp LIBS nf::refmodel nf::sim TIMEOUT 600)
