# The FPGA top through its pins: the EMIF bus master of the pin contract, sensor lines, the ADC
# model, gates and watchdog (tb_top.cpp says what is checked). About 0.4 M cycles.
if(NOT TARGET nf_rtl_top)
  return()
endif()
nf_rtl_testbench(tb_top BLOCK top SOURCES tb_top.cpp LIBS nf::refmodel nf::sim nlohmann_json::nlohmann_json TIMEOUT 120)
target_compile_definitions(tb_top PRIVATE NF_REGMAP_JSON="${PROJECT_SOURCE_DIR}/rtl/top/regmap.json")
# The top's own blocks, each against its refmodel (refmodel/top/), every output every clock.
# tb_frame_fifo: the 16-bit drop count wrapped (6.6*10^4 clocks), then 4*10^6 clocks (about 1.5 s)
# of random frames, reads, overflows and resets.
nf_rtl_testbench(tb_frame_fifo BLOCK frame_fifo SOURCES tb_frame_fifo.cpp LIBS nf::refmodel nf::regmap TIMEOUT 120)
# tb_emif_bridge: 10^6 random EMIF accesses (about 2.2*10^7 clocks, about 2 s) from a bus master of the pin
# contract, with a popping register file.
nf_rtl_testbench(tb_emif_bridge BLOCK emif_bridge SOURCES tb_emif_bridge.cpp LIBS nf::refmodel TIMEOUT 120)
# tb_timebase: 10^7 clocks, with resets after the first 2^16 us; tb_watchdog: a 2049 ms expiry
# (2*10^6 clocks), then 4*10^6 clocks of random ticks, timeouts and kicks; tb_irq: 2*10^6 clocks
# of events, edges and clears; tb_tx_port: 4*10^6 clocks of writes, read back from the line by the
# receiver model.
nf_rtl_testbench(tb_timebase BLOCK timebase SOURCES tb_timebase.cpp LIBS nf::refmodel TIMEOUT 120)
nf_rtl_testbench(tb_watchdog BLOCK watchdog SOURCES tb_watchdog.cpp LIBS nf::refmodel TIMEOUT 120)
nf_rtl_testbench(tb_irq BLOCK irq SOURCES tb_irq.cpp LIBS nf::refmodel TIMEOUT 120)
nf_rtl_testbench(tb_tx_port BLOCK tx_port SOURCES tb_tx_port.cpp LIBS nf::refmodel TIMEOUT 120)
# tb_adc_dual: 4*10^6 clocks of conversions against an ADC model on the pins (the first three
# at the longest period, 65535 clocks).
nf_rtl_testbench(tb_adc_dual BLOCK adc_dual SOURCES tb_adc_dual.cpp LIBS nf::refmodel TIMEOUT 120)
