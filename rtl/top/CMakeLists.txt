# The FPGA top (docs/fpga-flow.md "The top"): nf_top and its own blocks, with the register decode
# nf_regs and its package generated from rtl/top/regmap.json (cmake/NfRegmap.cmake).

set(common ../common/nf_sync2.sv ../common/nf_reset_sync.sv)
set(serial ../serial/nf_baud_gen.sv ../serial/nf_uart_rx.sv ../serial/nf_fifo.sv ../serial/nf_frame_asm.sv
           ../serial/nf_serial_port.sv ../serial/nf_uart_tx.sv)
set(encoder ../encoder/nf_cordic_stage.sv ../encoder/nf_cordic_vector.sv ../encoder/nf_encoder_correct.sv
            ../encoder/nf_encoder_stats.sv ../encoder/nf_encoder_track.sv ../encoder/nf_encoder_interp.sv)
set(motor ../motor/nf_pwm_leg.sv ../motor/nf_pwm.sv)
set(own nf_timebase.sv nf_watchdog.sv nf_emif_bridge.sv nf_adc_dual.sv nf_frame_fifo.sv nf_rx_port.sv
        nf_tx_port.sv nf_irq.sv)

# The top's own blocks, checked on their own (lint, Icarus, Yosys); tb_top exercises them in place.
nf_rtl_block(reset_sync TOP nf_reset_sync SOURCES ../common/nf_reset_sync.sv CHECKS_ONLY NO_RESOURCES)
nf_rtl_block(timebase TOP nf_timebase SOURCES nf_timebase.sv CHECKS_ONLY NO_RESOURCES)
nf_rtl_block(watchdog TOP nf_watchdog SOURCES nf_watchdog.sv CHECKS_ONLY NO_RESOURCES)
nf_rtl_block(irq TOP nf_irq SOURCES nf_irq.sv CHECKS_ONLY NO_RESOURCES)
nf_rtl_block(emif_bridge TOP nf_emif_bridge SOURCES ../common/nf_sync2.sv nf_emif_bridge.sv CHECKS_ONLY)
nf_rtl_block(adc_dual TOP nf_adc_dual SOURCES ../common/nf_sync2.sv nf_adc_dual.sv CHECKS_ONLY)
nf_rtl_block(frame_fifo TOP nf_frame_fifo SOURCES ../serial/nf_fifo.sv nf_frame_fifo.sv CHECKS_ONLY)
nf_rtl_block(tx_port TOP nf_tx_port SOURCES ../serial/nf_fifo.sv ../serial/nf_baud_gen.sv ../serial/nf_uart_tx.sv
             nf_tx_port.sv CHECKS_ONLY NO_RESOURCES)
nf_rtl_block(rx_port TOP nf_rx_port SOURCES ${common} ${serial} nf_frame_fifo.sv nf_rx_port.sv CHECKS_ONLY)

if(NOT DEFINED NF_REGS_SV OR NOT DEFINED NF_REGMAP_PKG_SV)
  message(STATUS "rtl/top: no register map generator (NF_REGS_SV), nf_top not registered")
  return()
endif()

# verilate() runs Verilator when CMake configures, so the generated files must exist by then; the
# build regenerates them when regmap.json changes (nf_regmap_gen) and Verilator runs again.
if(NOT EXISTS ${NF_REGS_SV} OR NOT EXISTS ${NF_REGMAP_PKG_SV})
  execute_process(COMMAND ${Python3_EXECUTABLE} ${NF_REGMAP_SCRIPT} --json ${NF_REGMAP_JSON}
                          --header ${NF_REGMAP_HEADER} --pkg ${NF_REGMAP_PKG_SV} --regs ${NF_REGS_SV}
                  RESULT_VARIABLE rc)
  if(rc)
    message(FATAL_ERROR "rtl/top: generating the register map failed (${rc})")
  endif()
endif()

# The whole top: Verilated (nf::rtl_top for C++ testbenches, nf::rtl_top_sc with SystemC ports for
# the virtual platform), lint, Icarus, Yosys synth_xilinx of everything, and its resources entry.
nf_rtl_block(top TOP nf_top SYSTEMC PACKAGES ${NF_REGMAP_PKG_SV}
             SOURCES ${common} ${serial} ${encoder} ${motor} ${own} ${NF_REGS_SV} nf_top.sv)
# The board wrapper (EMIF data as inout): lint, Icarus, Yosys only.
nf_rtl_block(board TOP nf_board PACKAGES ${NF_REGMAP_PKG_SV}
             SOURCES ${common} ${serial} ${encoder} ${motor} ${own} ${NF_REGS_SV} nf_top.sv nf_board.sv
             CHECKS_ONLY NO_RESOURCES)
if(TARGET nf_regmap_gen)
  add_dependencies(nf_rtl_top nf_regmap_gen)
  add_dependencies(nf_rtl_top_sc nf_regmap_gen)
endif()
