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
# nf::pins: top_pins.hpp and top_bind.hpp, generated from rtl/top/pins.json (cmake/NfPins.cmake).
target_link_libraries(nf_vp PUBLIC nf::sim nf::dsp_protocol nf::pins PRIVATE nf::options)

# ---- The platform on the FPGA top (rtl/top): a product feature (`northfinder simulate --fidelity
# rtl`), built whenever the RTL is, tests or not. platform.cpp holds the process's one sc_main.
add_library(nf_vp_platform STATIC platform.cpp bus_check.cpp rtl_firmware.cpp)
target_link_libraries(nf_vp_platform PUBLIC nf::vp nf::regmap nf::dsp_app fmt::fmt PRIVATE nf::options)

# The fast engine: the top's one Verilated model (nf::rtl_top, rtl/top/CMakeLists.txt: C++ mode,
# compiled -O3, FST tracing compiled in and opened only with --trace) clocked inside SystemC.
add_library(nf_vp_top_fast STATIC fast_top.cpp)
target_link_libraries(nf_vp_top_fast PUBLIC nf::vp nf::rtl_top)
# What a program links for run_rtl_scenario(): the platform, then the engine it calls.
add_library(nf_vp_rtl INTERFACE)
target_link_libraries(nf_vp_rtl INTERFACE nf_vp_platform nf_vp_top_fast)
add_library(nf::vp_rtl ALIAS nf_vp_rtl)

if(NF_BUILD_TESTS)
  add_executable(vp_bus_test vp_bus_test.cpp)
  target_link_libraries(vp_bus_test PRIVATE nf::vp_rtl nf::options)
  add_test(NAME systemc.vp_bus COMMAND vp_bus_test)
  set_tests_properties(systemc.vp_bus PROPERTIES LABELS "systemc" TIMEOUT 120)

  # The whole 2-position workflow on the RTL through the app, one shipped scenario at rtl fidelity
  # (the home to the index mark, BIT, GPS position from the RTK rover's long GGA, host SEEK, coarse
  # heading, two dwells of 0.5 s after 0.1 s of settling, a 180 deg turn at 480 deg/s between): the
  # exit status says north was found as the scenario expects, the heading with its sigma and the
  # HDT agreeing. About 4.7 s of instrument time, 4.7e8 clocks: about 5-6 min of CPU (docs/vp.md).
  add_test(NAME systemc.scenario.rtl.paper_table2_heading45_1min
           COMMAND northfinder simulate --fidelity rtl --quiet --json
                   --scenario ${PROJECT_SOURCE_DIR}/sim/scenarios/paper_table2_heading45_1min.json)
  # COST: CTest starts it first, so its ~6 minutes overlap the rest of the suite instead of trailing it.
  set_tests_properties(systemc.scenario.rtl.paper_table2_heading45_1min PROPERTIES LABELS "systemc;slow;scenario"
                       TIMEOUT 3600 COST 10000)
  # A fault through the RTL: the inclinometer's frames, through the FPGA's port, say the base is
  # tilted beyond the compensable range; the run must end in fault tilt_range with no heading
  # (about 1.3 s of instrument time, the home included).
  add_test(NAME systemc.scenario.rtl.fault_tilt_range
           COMMAND northfinder simulate --fidelity rtl --quiet --json
                   --scenario ${PROJECT_SOURCE_DIR}/sim/scenarios/fault_tilt_range.json)
  set_tests_properties(systemc.scenario.rtl.fault_tilt_range PROPERTIES LABELS "systemc;slow;scenario"
                       TIMEOUT 1800 COST 5000)
endif()

# The SystemC engine: the top helper's SystemC-mode model (nf_rtl_top_sc, PREFIX Vnf_top_sc).
if(TARGET nf_rtl_top_sc AND NF_BUILD_TESTS)
  add_library(nf_vp_top_sc STATIC sc_top.cpp)
  target_link_libraries(nf_vp_top_sc PUBLIC nf::vp nf_rtl_top_sc PRIVATE nf::options)
  add_executable(vp_bus_test_sc vp_bus_test.cpp)
  target_link_libraries(vp_bus_test_sc PRIVATE nf_vp_platform nf_vp_top_sc nf::options)
  add_test(NAME systemc.vp_bus_sc COMMAND vp_bus_test_sc)
  set_tests_properties(systemc.vp_bus_sc PROPERTIES LABELS "systemc" TIMEOUT 300)
endif()

# Verilator's SystemC mode on an existing block (nf_serial_port with sc_in/sc_out ports and an
# sc_clock, its line driven by the FOG module): with the sc engine only (-DNF_VP_SC_ENGINE=ON), as
# the platform's default engine does not use SystemC-mode models.
if(NF_VP_SC_ENGINE AND NF_BUILD_TESTS)
  add_library(nf_vp_serial_port_sc STATIC)
  verilate(nf_vp_serial_port_sc SYSTEMC PREFIX Vnf_serial_port_sc TOP_MODULE nf_serial_port
           SOURCES ${NF_SERIAL_PKG_SV} ${PROJECT_SOURCE_DIR}/rtl/common/nf_sync2.sv ${PROJECT_SOURCE_DIR}/rtl/serial/nf_baud_gen.sv
                   ${PROJECT_SOURCE_DIR}/rtl/serial/nf_uart_rx.sv ${PROJECT_SOURCE_DIR}/rtl/serial/nf_fifo.sv
                   ${PROJECT_SOURCE_DIR}/rtl/serial/nf_serial_rx.sv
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
endif()
