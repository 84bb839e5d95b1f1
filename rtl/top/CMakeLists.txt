# The FPGA top (docs/fpga-flow.md "The top"): nf_top and its own blocks, with the register decode
# nf_regs and its package generated from rtl/top/regmap.json (cmake/NfRegmap.cmake).

set(common ../common/nf_sync2.sv ../common/nf_reset_sync.sv)
set(serial_rx ../serial/nf_baud_gen.sv ../serial/nf_uart_rx.sv ../serial/nf_fifo.sv ../serial/nf_serial_rx.sv)
set(serial ${serial_rx} ../serial/nf_frame_engine.sv ../serial/nf_uart_tx.sv)
set(encoder ../common/nf_valid_pipe.sv
            ../encoder/nf_cordic_vector.sv ../encoder/nf_encoder_correct.sv
            ../encoder/nf_encoder_stats.sv ../encoder/nf_encoder_mag.sv ../encoder/nf_encoder_track.sv ../encoder/nf_encoder_interp.sv)
set(motor ../motor/nf_pwm_leg.sv ../motor/nf_pwm.sv)
set(own nf_timebase.sv nf_watchdog.sv nf_emif_bridge.sv nf_adc_dual.sv nf_frame_fifo.sv nf_rx_port.sv
        nf_tx_port.sv nf_enc_port.sv nf_irq.sv)

# The top's own blocks, checked on their own (lint, Icarus, Yosys; Verilated for their testbenches in
# testbench/top/, CHECKS_ONLY where there is none yet); tb_top exercises them in place.
nf_rtl_block(reset_sync TOP nf_reset_sync SOURCES ../common/nf_reset_sync.sv CHECKS_ONLY NO_RESOURCES)
# Blocks with properties (docs/formal.md) are Verilated with them (--assert -DFORMAL): their
# testbenches check every assert every clock, beside the proofs of formal/.
nf_rtl_block(timebase TOP nf_timebase PACKAGES ${NF_TOP_PKG_SV} SOURCES nf_timebase.sv VERILATOR_ARGS --assert -DFORMAL NO_RESOURCES)
nf_rtl_block(watchdog TOP nf_watchdog PACKAGES ${NF_TOP_PKG_SV} SOURCES nf_watchdog.sv VERILATOR_ARGS --assert -DFORMAL NO_RESOURCES)
nf_rtl_block(irq TOP nf_irq SOURCES nf_irq.sv VERILATOR_ARGS --assert -DFORMAL NO_RESOURCES)
nf_rtl_block(emif_bridge TOP nf_emif_bridge SOURCES ../common/nf_sync2.sv nf_emif_bridge.sv VERILATOR_ARGS --assert -DFORMAL)
nf_rtl_block(adc_dual TOP nf_adc_dual PACKAGES ${NF_TOP_PKG_SV} SOURCES ../common/nf_sync2.sv nf_adc_dual.sv)
nf_rtl_block(frame_fifo TOP nf_frame_fifo PACKAGES ${NF_TOP_PKG_SV} SOURCES ../serial/nf_fifo.sv nf_frame_fifo.sv VERILATOR_ARGS --assert -DFORMAL)
nf_rtl_block(tx_port TOP nf_tx_port PACKAGES ${NF_SERIAL_PKG_SV} ${NF_TOP_PKG_SV} SOURCES ../serial/nf_fifo.sv ../serial/nf_baud_gen.sv ../serial/nf_uart_tx.sv
             nf_tx_port.sv NO_RESOURCES)
nf_rtl_block(rx_port TOP nf_rx_port PACKAGES ${NF_REGMAP_PKG_SV} ${NF_SERIAL_PKG_SV} ${NF_TOP_PKG_SV}
             SOURCES ${common} ${serial_rx} nf_frame_fifo.sv nf_rx_port.sv CHECKS_ONLY)
nf_rtl_block(enc_port TOP nf_enc_port PACKAGES ${NF_ENCODER_PKG_SV} ${NF_TOP_PKG_SV}
             SOURCES ../common/nf_sync2.sv nf_adc_dual.sv ${encoder} nf_enc_port.sv CHECKS_ONLY)

# NF_REGMAP_PKG_SV, NF_REGS_SV and NF_REGS_INCLUDE_DIR (nf_regs_wiring.svh, which nf_top includes):
# cmake/NfRegmap.cmake (generated at configure time, since verilate() runs Verilator then, and
# again by nf_regmap_gen when regmap.json changes).

# The whole top: Verilated (nf::rtl_top for tb_top and the virtual platform's fast engine, the one
# model of the top, compiled for speed since the platform runs it for 10^8 clocks and more;
# nf::rtl_top_sc with SystemC ports for the platform's sc engine), lint, Icarus, Yosys synth_xilinx
# of everything, and its resources entry.
if(NF_VP_SC_ENGINE)
  set(nf_top_systemc SYSTEMC)
endif()
# Every package: the register map and each block's constants (cmake/NfConsts.cmake).
set(top_pkgs ${NF_REGMAP_PKG_SV} ${NF_CONSTS_PKGS})
nf_rtl_block(top TOP nf_top ${nf_top_systemc} PACKAGES ${top_pkgs}
             INCLUDES ${NF_REGS_INCLUDE_DIR}
             SOURCES ${common} ${serial} ${encoder} ${motor} ${own} ${NF_REGS_SV} nf_top.sv
             VERILATOR_ARGS -O3 OPT_FAST -O3 XC7_CHECK)
# The top's pins by construction (scripts/check_top_io.py): every output straight from a flop, every
# input only into flops, but for the pins it lists with their reason and XDC constraint. About 20 s
# of CPU (a generic Yosys synthesis of the flattened top).
get_property(top_sources GLOBAL PROPERTY NF_RTL_BLOCK_top_SOURCES)
if(NF_BUILD_TESTS)
  add_test(NAME rtl.top_io COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/scripts/check_top_io.py --top nf_top
                                   --include ${NF_REGS_INCLUDE_DIR}
                                   --include ${CMAKE_CURRENT_SOURCE_DIR}/../serial ${top_sources})
  set_tests_properties(rtl.top_io PROPERTIES LABELS "rtl;lint" TIMEOUT 300)
  add_test(NAME rtl.top_io.rules COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tests/top_io/check_top_io_test.py)
  set_tests_properties(rtl.top_io.rules PROPERTIES LABELS "unit" TIMEOUT 30)
endif()
# The whole top's synth_xilinx takes 1-2 minutes alone here, and was seen past the blocks' 300 s
# under a load of 9 (two builds beside the suite): it gets more room than a block's.
set_tests_properties(rtl.yosys.top PROPERTIES TIMEOUT 900)
# The board wrapper (EMIF data as inout; generated from rtl/top/pins.json, cmake/NfPins.cmake): lint and Icarus as every file; Yosys synth_xilinx with
# -iopad (the tri-state becomes the data pins' IOBUFs, which -noiopad cannot map) and nf_top read
# with -lib, as a black box: rtl.yosys.top synthesizes the top itself, and twice would double the
# CI time. Yosys 0.23 warns that its tri-state support is limited at the one `assign ... 'z`: that
# line is filtered out, any other warning or error fails the test.
set(board_dirs -y ${CMAKE_CURRENT_SOURCE_DIR} -y ${CMAKE_CURRENT_SOURCE_DIR}/../common
               -y ${CMAKE_CURRENT_SOURCE_DIR}/../serial -y ${CMAKE_CURRENT_SOURCE_DIR}/../encoder
               -y ${CMAKE_CURRENT_SOURCE_DIR}/../motor)
get_filename_component(regs_dir ${NF_REGS_SV} DIRECTORY)
add_test(NAME rtl.lint.nf_board
         COMMAND ${VERILATOR_BIN} --lint-only -Wall --top-module nf_board ${board_dirs} -y ${regs_dir} -I${regs_dir}
                 ${top_pkgs} ${NF_BOARD_SV})
add_test(NAME rtl.icarus.nf_board
         COMMAND ${NF_IVERILOG} -g2012 -Wall -Y .sv ${board_dirs} -y ${regs_dir} -I${regs_dir}
                 -I${CMAKE_CURRENT_SOURCE_DIR}/../serial -s nf_board
                 -o ${CMAKE_CURRENT_BINARY_DIR}/nf_board.vvp ${top_pkgs} ${NF_BOARD_SV})
add_test(NAME rtl.yosys.board
         COMMAND bash -c "set -o pipefail; ${NF_YOSYS} -q -p 'read_verilog -sv -lib -I${regs_dir} ${NF_REGMAP_PKG_SV} ${NF_TOP_PKG_SV} ${CMAKE_CURRENT_SOURCE_DIR}/nf_top.sv; read_verilog -sv ${NF_BOARD_SV}; synth_xilinx -family xc7 -flatten -iopad -top nf_board; check -assert' 2>&1 | { grep -v 'only limited support for tri-state' || true; }")
set_tests_properties(rtl.lint.nf_board rtl.icarus.nf_board PROPERTIES LABELS "rtl;lint" TIMEOUT 60
                     FAIL_REGULAR_EXPRESSION "[Ww]arning|[Ss]orry|[Ee]rror")
set_tests_properties(rtl.yosys.board PROPERTIES LABELS "rtl;lint" TIMEOUT 120 FAIL_REGULAR_EXPRESSION "[Ww]arning|ERROR")
if(TARGET nf_regmap_gen)
  add_dependencies(nf_rtl_top nf_regmap_gen)
  if(TARGET nf_rtl_top_sc)
    add_dependencies(nf_rtl_top_sc nf_regmap_gen)
  endif()
endif()
