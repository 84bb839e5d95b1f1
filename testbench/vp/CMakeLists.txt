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
  sim_plant.cpp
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
