# The SystemC virtual platform (docs/vp.md): the Verilated FPGA top on its pins, the devices around
# it (sensors on serial lines, host, encoder ADC, H-bridge and motor), the firmware as an SC_THREAD
# on the EMIF bus. CTest label `systemc`.

# The devices and the bus, independent of the engine that runs the top.
add_library(nf_vp STATIC
  dual_adc.cpp
  emif_bus.cpp
  hbridge_motor.cpp
  host_port.cpp
  serial_sensor.cpp
  uart_wave.cpp
)
add_library(nf::vp ALIAS nf_vp)
# Debian's SystemC (headers and libsystemc.so, no CMake package): Verilator's finder links it PUBLIC.
verilator_link_systemc(nf_vp)
target_include_directories(nf_vp PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(nf_vp PUBLIC nf::sim nf::dsp_protocol PRIVATE nf::options)

# The integration proven on an existing block: nf_serial_port Verilated in SystemC mode, its line
# driven by the FOG module.
add_library(nf_vp_serial_port_sc STATIC)
verilate(nf_vp_serial_port_sc SYSTEMC PREFIX Vnf_serial_port_sc TOP_MODULE nf_serial_port
         SOURCES ${PROJECT_SOURCE_DIR}/rtl/common/nf_sync2.sv ${PROJECT_SOURCE_DIR}/rtl/serial/nf_baud_gen.sv
                 ${PROJECT_SOURCE_DIR}/rtl/serial/nf_uart_rx.sv ${PROJECT_SOURCE_DIR}/rtl/serial/nf_fifo.sv
                 ${PROJECT_SOURCE_DIR}/rtl/serial/nf_frame_asm.sv ${PROJECT_SOURCE_DIR}/rtl/serial/nf_serial_port.sv
         VERILATOR_ARGS -y ${PROJECT_SOURCE_DIR}/rtl/common -y ${PROJECT_SOURCE_DIR}/rtl/serial -Wno-fatal
                        --x-assign fast --x-initial fast -O3)
target_link_libraries(nf_vp_serial_port_sc PUBLIC Threads::Threads)
verilator_link_systemc(nf_vp_serial_port_sc)
get_target_property(_vinc nf_vp_serial_port_sc INCLUDE_DIRECTORIES)
target_include_directories(nf_vp_serial_port_sc SYSTEM INTERFACE ${_vinc})

add_executable(vp_serial_port_sc_test serial_port_sc_test.cpp)
target_link_libraries(vp_serial_port_sc_test PRIVATE nf_vp_serial_port_sc nf::vp nf::refmodel nf::options)
add_test(NAME systemc.serial_port_sc COMMAND vp_serial_port_sc_test)
set_tests_properties(systemc.serial_port_sc PROPERTIES LABELS "systemc" TIMEOUT 120 PASS_REGULAR_EXPRESSION "PASS")

# ---- The platform on the FPGA top (rtl/top: branch `top`).
add_library(nf_vp_platform STATIC platform.cpp bus_check.cpp rtl_firmware.cpp)
target_link_libraries(nf_vp_platform PUBLIC nf::vp nf::regmap nf::dsp_app fmt::fmt PRIVATE nf::options)

# The fast engine: nf_top Verilated in C++ mode for speed (-O3, X values fast, no X randomization;
# FST tracing compiled in, opened only with --fst), sources as the top's nf_rtl_block registered them.
get_property(_nf_top_sources GLOBAL PROPERTY NF_RTL_BLOCK_top_SOURCES)
if(_nf_top_sources)
  set(_dirs "")
  foreach(_src IN LISTS _nf_top_sources)
    get_filename_component(_dir "${_src}" DIRECTORY)
    list(APPEND _dirs "${_dir}")
  endforeach()
  list(REMOVE_DUPLICATES _dirs)
  set(_ydirs "")
  foreach(_dir IN LISTS _dirs)
    list(APPEND _ydirs -y "${_dir}")
  endforeach()
  add_library(nf_vp_top_fast STATIC fast_top.cpp)
  verilate(nf_vp_top_fast TRACE_FST PREFIX Vnf_top TOP_MODULE nf_top SOURCES ${_nf_top_sources}
           VERILATOR_ARGS ${_ydirs} -Wno-fatal --x-assign fast --x-initial fast -O3
           OPT_FAST -O3)
  target_link_libraries(nf_vp_top_fast PUBLIC nf::vp Threads::Threads)
  if(TARGET nf_regmap_gen)
    add_dependencies(nf_vp_top_fast nf_regmap_gen)
  endif()
  get_target_property(_vinc nf_vp_top_fast INCLUDE_DIRECTORIES)
  target_include_directories(nf_vp_top_fast SYSTEM PRIVATE ${_vinc})
  # What a program links for run_rtl_scenario(): the platform, then the engine it calls.
  add_library(nf_vp_rtl INTERFACE)
  target_link_libraries(nf_vp_rtl INTERFACE nf_vp_platform nf_vp_top_fast)
  add_library(nf::vp_rtl ALIAS nf_vp_rtl)

  add_executable(vp_bus_test vp_bus_test.cpp)
  target_link_libraries(vp_bus_test PRIVATE nf::vp_rtl nf::options)
  add_test(NAME systemc.vp_bus COMMAND vp_bus_test)
  set_tests_properties(systemc.vp_bus PROPERTIES LABELS "systemc" TIMEOUT 120)

  # northfinder simulate --fidelity rtl (apps/northfinder/rtl_fidelity.cpp).
  target_sources(nf_northfinder_core PRIVATE ${PROJECT_SOURCE_DIR}/apps/northfinder/rtl_fidelity.cpp)
  target_link_libraries(nf_northfinder_core PRIVATE nf::vp_rtl)

  # vp_run: one scenario, the verdict as exit code (docs/vp.md).
  add_executable(vp_run vp_main.cpp)
  target_link_libraries(vp_run PRIVATE nf::vp_rtl CLI11::CLI11 nf::options)
  # The whole 2-position workflow on the RTL through the app, one shipped scenario at rtl fidelity
  # (BIT, GPS position, host SEEK, coarse heading, two dwells of 0.5 s after 0.1 s of settling, a
  # 180 deg turn at 240 deg/s between): the exit status says north was found as the scenario
  # expects, the heading with its sigma. About 3 s of instrument time, 3e8 clocks: about 5 min of
  # CPU (docs/vp.md). vp_run runs the same platform from its own flags.
  add_test(NAME systemc.scenario.rtl.paper_table2_heading45_1min
           COMMAND northfinder simulate --fidelity rtl --quiet --json
                   --scenario ${PROJECT_SOURCE_DIR}/sim/scenarios/paper_table2_heading45_1min.json)
  # COST: CTest starts it first, so its ~6 minutes overlap the rest of the suite instead of trailing it.
  set_tests_properties(systemc.scenario.rtl.paper_table2_heading45_1min PROPERTIES LABELS "systemc;slow;scenario"
                       TIMEOUT 3600 COST 10000)
  # A fault through the RTL: the inclinometer's frames, through the FPGA's port, say the base is
  # tilted beyond the compensable range; the run must end in fault tilt_range with no heading
  # (about 0.55 s of instrument time).
  add_test(NAME systemc.scenario.rtl.fault_tilt_range
           COMMAND northfinder simulate --fidelity rtl --quiet --json
                   --scenario ${PROJECT_SOURCE_DIR}/sim/scenarios/fault_tilt_range.json)
  set_tests_properties(systemc.scenario.rtl.fault_tilt_range PROPERTIES LABELS "systemc;slow;scenario"
                       TIMEOUT 1800 COST 5000)
else()
  message(STATUS "testbench/vp: no nf_top block registered yet (rtl/top): the platform's top engines are not built")
  target_sources(nf_northfinder_core PRIVATE ${PROJECT_SOURCE_DIR}/apps/northfinder/rtl_fidelity_off.cpp)
endif()

# The SystemC engine: the top helper's SystemC-mode model (nf_rtl_top_sc, PREFIX Vnf_top_sc).
if(TARGET nf_rtl_top_sc)
  add_library(nf_vp_top_sc STATIC sc_top.cpp)
  target_link_libraries(nf_vp_top_sc PUBLIC nf::vp nf_rtl_top_sc PRIVATE nf::options)
  add_executable(vp_bus_test_sc vp_bus_test.cpp)
  target_link_libraries(vp_bus_test_sc PRIVATE nf_vp_platform nf_vp_top_sc nf::options)
  add_test(NAME systemc.vp_bus_sc COMMAND vp_bus_test_sc)
  set_tests_properties(systemc.vp_bus_sc PROPERTIES LABELS "systemc" TIMEOUT 300)
endif()
