# The serial blocks: RTL against the refmodel, every output every cycle (docs/protocols.md).
# The two longest regressions run a shorter random part in CI (a new seed every run) and their full
# default by hand and in the coverage build (docs/coverage.md's figures).
set(uart_rx_samples --samples 400000)
set(serial_port_samples --samples 200000)
if(NF_COVERAGE)
  set(uart_rx_samples "")
  set(serial_port_samples "")
endif()
# tb_uart_rx: directed cases and random bytes: 4e5 in CI (about 30 s here), 7e5 by default (5e8 cycles).
nf_rtl_testbench(tb_uart_rx BLOCK uart_rx SOURCES tb_uart_rx.cpp LIBS nf::refmodel nf::sim ARGS ${uart_rx_samples}
                 TIMEOUT 600)
# tb_serial_port: line -> frames and counters; directed cases and random bytes: 2e5 in CI (about 30 s),
# 3.5e5 by default.
nf_rtl_testbench(tb_serial_port BLOCK serial_port SOURCES tb_serial_port.cpp LIBS nf::refmodel nf::sim
                 ARGS ${serial_port_samples} TIMEOUT 600)
# tb_frame_asm: byte-level, full speed to sparse, 10^6 bytes (a few seconds).
nf_rtl_testbench(tb_frame_asm BLOCK frame_asm SOURCES tb_frame_asm.cpp LIBS nf::refmodel nf::sim TIMEOUT 300)
# tb_frame_engine: six ports, each its own profile and rate, 6*10^5 bytes.
nf_rtl_testbench(tb_frame_engine BLOCK frame_engine SOURCES tb_frame_engine.cpp LIBS nf::refmodel nf::sim TIMEOUT 300)
# tb_frame_engine4: the same on four ports (NPorts = 4: the pipeline with no slack), 2*10^5 bytes.
nf_rtl_testbench(tb_frame_engine4 BLOCK frame_engine4 SOURCES tb_frame_engine.cpp LIBS nf::refmodel nf::sim
                 ARGS --samples 200000 TIMEOUT 300)
target_compile_definitions(tb_frame_engine4 PRIVATE NF_FRAME_ENGINE_PORTS=4)
# tb_frame_engine1: one port in four slots (three empty), 10^5 bytes.
nf_rtl_testbench(tb_frame_engine1 BLOCK frame_engine1 SOURCES tb_frame_engine.cpp LIBS nf::refmodel nf::sim
                 ARGS --samples 100000 TIMEOUT 300)
target_compile_definitions(tb_frame_engine1 PRIVATE NF_FRAME_ENGINE_PORTS=1)
# tb_frame_engine3: three ports in four slots (one empty), 10^5 bytes.
nf_rtl_testbench(tb_frame_engine3 BLOCK frame_engine3 SOURCES tb_frame_engine.cpp LIBS nf::refmodel nf::sim
                 ARGS --samples 100000 TIMEOUT 300)
target_compile_definitions(tb_frame_engine3 PRIVATE NF_FRAME_ENGINE_PORTS=3)
# tb_fifo: 2*10^6 clocks of random traffic plus the directed overrun cases.
nf_rtl_testbench(tb_fifo BLOCK fifo SOURCES tb_fifo.cpp LIBS nf::refmodel TIMEOUT 300)
# tb_uart_tx: 3*10^4 bytes, read back by the receiver model.
nf_rtl_testbench(tb_uart_tx BLOCK uart_tx SOURCES tb_uart_tx.cpp LIBS nf::refmodel TIMEOUT 300)
