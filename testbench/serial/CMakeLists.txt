# The serial blocks: RTL against the refmodel, every output every cycle (docs/protocols.md).
# tb_uart_rx: directed cases and 7e5 random bytes, about 5e8 cycles (~60 s here).
nf_rtl_testbench(tb_uart_rx BLOCK uart_rx SOURCES tb_uart_rx.cpp LIBS nf::refmodel nf::sim TIMEOUT 600)
# tb_serial_port: line -> frames and counters; directed cases and 3.5e5 random bytes.
nf_rtl_testbench(tb_serial_port BLOCK serial_port SOURCES tb_serial_port.cpp LIBS nf::refmodel nf::sim TIMEOUT 600)
# tb_frame_asm: byte-level, full speed to sparse, 10^6 bytes (a few seconds).
nf_rtl_testbench(tb_frame_asm BLOCK frame_asm SOURCES tb_frame_asm.cpp LIBS nf::refmodel nf::sim TIMEOUT 300)
# tb_fifo: 2*10^6 clocks of random traffic plus the directed overrun cases.
nf_rtl_testbench(tb_fifo BLOCK fifo SOURCES tb_fifo.cpp LIBS nf::refmodel TIMEOUT 300)
# tb_uart_tx: 3*10^4 bytes, read back by the receiver model.
nf_rtl_testbench(tb_uart_tx BLOCK uart_tx SOURCES tb_uart_tx.cpp LIBS nf::refmodel TIMEOUT 300)
