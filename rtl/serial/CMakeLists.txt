# The serial receive path and the output port's transmitter (DESIGN.md "Block contracts",
# docs/protocols.md "FPGA side").
set(uart_rx_sources ../common/nf_sync2.sv nf_baud_gen.sv nf_uart_rx.sv)
# With its properties (formal.uart_rx, docs/formal.md) checked every clock by tb_uart_rx.
# The blocks' constants: the package nf_serial_pkg (refmodel/serial/serial_consts.json).
nf_rtl_block(uart_rx TOP nf_uart_rx PACKAGES ${NF_SERIAL_PKG_SV} SOURCES ${uart_rx_sources} VERILATOR_ARGS --assert -DFORMAL)
# The FIFO as the testbench drives it (12-bit words, 8 deep, so it is full often); the port's
# 44-bit, 16-deep instance is in the serial_port figures. With its properties (formal.fifo,
# docs/formal.md) checked every clock.
nf_rtl_block(fifo TOP nf_fifo SOURCES nf_fifo.sv VERILATOR_ARGS -GWidth=12 -GDepth=8 --assert -DFORMAL NO_RESOURCES)
nf_rtl_block(frame_asm TOP nf_frame_asm PACKAGES ${NF_SERIAL_PKG_SV} SOURCES nf_frame_engine.sv nf_frame_asm.sv)
# The six receive ports' frame assemblers in one time-shared scanner (docs/protocols.md).
nf_rtl_block(frame_engine TOP nf_frame_engine PACKAGES ${NF_SERIAL_PKG_SV} SOURCES nf_frame_engine.sv)
# The same on four ports, the fewest its pipeline takes with every slot a port (tb_frame_engine4),
# and on one and three ports, three and one slots empty (tb_frame_engine1, nf_serial_port's
# assembler; tb_frame_engine3).
nf_rtl_block(frame_engine4 TOP nf_frame_engine PACKAGES ${NF_SERIAL_PKG_SV} SOURCES nf_frame_engine.sv
             VERILATOR_ARGS -GNPorts=4 NO_RESOURCES)
nf_rtl_block(frame_engine1 TOP nf_frame_engine PACKAGES ${NF_SERIAL_PKG_SV} SOURCES nf_frame_engine.sv
             VERILATOR_ARGS -GNPorts=1 NO_RESOURCES)
nf_rtl_block(frame_engine3 TOP nf_frame_engine PACKAGES ${NF_SERIAL_PKG_SV} SOURCES nf_frame_engine.sv
             VERILATOR_ARGS -GNPorts=3 NO_RESOURCES)
nf_rtl_block(uart_tx TOP nf_uart_tx PACKAGES ${NF_SERIAL_PKG_SV} SOURCES nf_baud_gen.sv nf_uart_tx.sv)
nf_rtl_block(serial_port TOP nf_serial_port PACKAGES ${NF_SERIAL_PKG_SV}
             SOURCES ${uart_rx_sources} nf_fifo.sv nf_serial_rx.sv nf_frame_engine.sv nf_frame_asm.sv nf_serial_port.sv)
