# The pin table: rtl/top/pins.json is the one source of the FPGA top's pins; scripts/gen_pins.py
# generates from it
#   at build time, into ${CMAKE_BINARY_DIR}/generated/vp/ (only the build uses them):
#     top_pins.hpp   (nf::vp::TopPins, the virtual platform's pin signals, and its clock)
#     top_bind.hpp   (nf::vp::top_bind: the two engines' bindings and the devices')
#   committed (read without CMake: the vendor flow, the docs), rewritten by the `pins_files` target:
#     rtl/top/nf_top.sv                  the port list, between its "BEGIN pins" / "END pins" lines
#     rtl/top/generated/nf_board.sv      the board wrapper (inout pins and their tri-states)
#     constraints/nf_top_xc7a35t.xdc     pin, I/O standard, pull, clock and false-path lines (block)
#     docs/fpga-flow.md                  the pin table (block)
# and it provides
#   nf::pins        INTERFACE library: include dir generated/ (#include "vp/top_pins.hpp");
#   CTests pins.generated_current (the committed outputs are what the table gives now) and
#   pins.reject_bad_input (tests/pins/reject_test.py).

include_guard(GLOBAL)

find_package(Python3 REQUIRED COMPONENTS Interpreter)

set(NF_PINS_JSON ${PROJECT_SOURCE_DIR}/rtl/top/pins.json)
set(NF_PINS_SCRIPT ${PROJECT_SOURCE_DIR}/scripts/gen_pins.py)
set(NF_PINS_GEN_DIR ${CMAKE_BINARY_DIR}/generated)
set(NF_PINS_VP_PINS ${NF_PINS_GEN_DIR}/vp/top_pins.hpp)
set(NF_PINS_VP_BIND ${NF_PINS_GEN_DIR}/vp/top_bind.hpp)
set(NF_BOARD_SV ${PROJECT_SOURCE_DIR}/rtl/top/generated/nf_board.sv)
set(NF_PINS_COMMITTED
    --top ${PROJECT_SOURCE_DIR}/rtl/top/nf_top.sv --board ${NF_BOARD_SV}
    --xdc ${PROJECT_SOURCE_DIR}/constraints/nf_top_xc7a35t.xdc --doc ${PROJECT_SOURCE_DIR}/docs/fpga-flow.md)

# A broken table stops the configure with the generator's message (and a json or script change
# reconfigures).
execute_process(
  COMMAND ${Python3_EXECUTABLE} ${NF_PINS_SCRIPT} --json ${NF_PINS_JSON} --vp-pins ${NF_PINS_VP_PINS}
          --vp-bind ${NF_PINS_VP_BIND}
  RESULT_VARIABLE _nf_pins_rc ERROR_VARIABLE _nf_pins_err)
if(NOT _nf_pins_rc EQUAL 0)
  message(FATAL_ERROR "rtl/top/pins.json refused by scripts/gen_pins.py:\n${_nf_pins_err}")
endif()
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${NF_PINS_JSON} ${NF_PINS_SCRIPT})

add_custom_command(
  OUTPUT ${NF_PINS_VP_PINS} ${NF_PINS_VP_BIND}
  COMMAND ${Python3_EXECUTABLE} ${NF_PINS_SCRIPT} --json ${NF_PINS_JSON} --vp-pins ${NF_PINS_VP_PINS}
          --vp-bind ${NF_PINS_VP_BIND}
  # The script leaves unchanged files alone; touch them so the rule is not rerun every build.
  COMMAND ${CMAKE_COMMAND} -E touch ${NF_PINS_VP_PINS} ${NF_PINS_VP_BIND}
  DEPENDS ${NF_PINS_JSON} ${NF_PINS_SCRIPT}
  COMMENT "Generating the virtual platform's pins (top_pins.hpp, top_bind.hpp)" VERBATIM)
add_custom_target(nf_pins_gen ALL DEPENDS ${NF_PINS_VP_PINS} ${NF_PINS_VP_BIND})

add_library(nf_pins INTERFACE)
add_library(nf::pins ALIAS nf_pins)
target_include_directories(nf_pins INTERFACE ${NF_PINS_GEN_DIR})
add_dependencies(nf_pins nf_pins_gen)

add_custom_target(pins_files
  COMMAND ${Python3_EXECUTABLE} ${NF_PINS_SCRIPT} --json ${NF_PINS_JSON} ${NF_PINS_COMMITTED}
  DEPENDS ${NF_PINS_JSON} ${NF_PINS_SCRIPT}
  COMMENT "Writing nf_top's ports, nf_board, the XDC pins and docs/fpga-flow.md's table from rtl/top/pins.json"
  VERBATIM)

if(NF_BUILD_TESTS)
  add_test(NAME pins.generated_current
           COMMAND ${Python3_EXECUTABLE} ${NF_PINS_SCRIPT} --json ${NF_PINS_JSON} ${NF_PINS_COMMITTED} --check)
  set_tests_properties(pins.generated_current PROPERTIES LABELS unit TIMEOUT 30)
  # Broken tables (small patches on the live one) and an XDC naming an unknown port are refused.
  add_test(NAME pins.reject_bad_input
           COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tests/pins/reject_test.py --script ${NF_PINS_SCRIPT}
                   --json ${NF_PINS_JSON} --xdc ${PROJECT_SOURCE_DIR}/constraints/nf_top_xc7a35t.xdc)
  set_tests_properties(pins.reject_bad_input PROPERTIES LABELS unit TIMEOUT 30)
endif()
