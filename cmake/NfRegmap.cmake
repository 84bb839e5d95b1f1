# The register map: rtl/top/regmap.json is the one source; scripts/gen_regmap.py generates at build
# time, into ${CMAKE_BINARY_DIR}/generated/:
#   dsp/hal/registers.hpp    (C++, namespace nf::dsp::hal::reg)
#   sim/register_file.hpp    (C++, namespace nf::sim::regfile: the register-file model the FPGA
#                            models plug their blocks into)
#   rtl/nf_regmap_pkg.sv     (package nf_regmap_pkg)  -> NF_REGMAP_PKG_SV
#   rtl/nf_regs.sv           (module nf_regs)         -> NF_REGS_SV
#   rtl/nf_regs_wiring.svh   (nf_top's field nets and its nf_regs instance, `included; the folder
#                            is NF_REGS_INCLUDE_DIR)
# and it provides
#   nf::regmap      INTERFACE library: include dir generated/ (#include "dsp/hal/registers.hpp",
#                   "sim/register_file.hpp"),
#                   depends on the generation;
#   nf_regmap_gen   the generation target (an RTL target using the .sv files adds a dependency on it:
#                   add_dependencies(nf_rtl_<name> nf_regmap_gen));
#   registers_doc   rewrites the committed docs/registers.md;
#   CTests regmap.docs_current, regmap.reject_bad_input.*, regmap.lint.{verilator,icarus,yosys}.

include_guard(GLOBAL)

find_package(Python3 REQUIRED COMPONENTS Interpreter)

set(NF_REGMAP_JSON ${PROJECT_SOURCE_DIR}/rtl/top/regmap.json)
set(NF_REGMAP_SCRIPT ${PROJECT_SOURCE_DIR}/scripts/gen_regmap.py)
set(NF_REGMAP_DOC ${PROJECT_SOURCE_DIR}/docs/registers.md)
set(NF_REGMAP_GEN_DIR ${CMAKE_BINARY_DIR}/generated)
set(NF_REGMAP_HEADER ${NF_REGMAP_GEN_DIR}/dsp/hal/registers.hpp)
set(NF_REGMAP_REGFILE ${NF_REGMAP_GEN_DIR}/sim/register_file.hpp)
set(NF_REGMAP_PKG_SV ${NF_REGMAP_GEN_DIR}/rtl/nf_regmap_pkg.sv)
set(NF_REGS_SV ${NF_REGMAP_GEN_DIR}/rtl/nf_regs.sv)
set(NF_REGS_WIRING_SVH ${NF_REGMAP_GEN_DIR}/rtl/nf_regs_wiring.svh)
set(NF_REGS_INCLUDE_DIR ${NF_REGMAP_GEN_DIR}/rtl)
file(GLOB NF_REGMAP_TEMPLATES ${PROJECT_SOURCE_DIR}/scripts/regmap/*.tpl)

# Also at configure time: verilate() runs Verilator while configuring, so an RTL target that lists
# NF_REGS_SV needs the file to exist then. A json or script change reconfigures (and a broken map
# stops the configure with the generator's message).
execute_process(
  COMMAND ${Python3_EXECUTABLE} ${NF_REGMAP_SCRIPT} --json ${NF_REGMAP_JSON}
          --header ${NF_REGMAP_HEADER} --regfile ${NF_REGMAP_REGFILE} --pkg ${NF_REGMAP_PKG_SV}
          --regs ${NF_REGS_SV} --wiring ${NF_REGS_WIRING_SVH}
  RESULT_VARIABLE _nf_regmap_rc ERROR_VARIABLE _nf_regmap_err)
if(NOT _nf_regmap_rc EQUAL 0)
  message(FATAL_ERROR "rtl/top/regmap.json refused by scripts/gen_regmap.py:\n${_nf_regmap_err}")
endif()
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${NF_REGMAP_JSON} ${NF_REGMAP_SCRIPT}
                                                               ${NF_REGMAP_TEMPLATES})

# At build time (the same files; targets in other directories that use them add a dependency on
# nf_regmap_gen, nf::regmap carries it).
# The script leaves unchanged files alone and the rule's own output is a stamp: a template or json
# edit rebuilds only what includes a file whose text changed.
set(NF_REGMAP_STAMP ${NF_REGMAP_GEN_DIR}/regmap.stamp)
add_custom_command(
  OUTPUT ${NF_REGMAP_STAMP}
  BYPRODUCTS ${NF_REGMAP_HEADER} ${NF_REGMAP_REGFILE} ${NF_REGMAP_PKG_SV} ${NF_REGS_SV} ${NF_REGS_WIRING_SVH}
  COMMAND ${Python3_EXECUTABLE} ${NF_REGMAP_SCRIPT} --json ${NF_REGMAP_JSON}
          --header ${NF_REGMAP_HEADER} --regfile ${NF_REGMAP_REGFILE} --pkg ${NF_REGMAP_PKG_SV}
          --regs ${NF_REGS_SV} --wiring ${NF_REGS_WIRING_SVH}
  COMMAND ${CMAKE_COMMAND} -E touch ${NF_REGMAP_STAMP}
  DEPENDS ${NF_REGMAP_JSON} ${NF_REGMAP_SCRIPT} ${NF_REGMAP_TEMPLATES}
  COMMENT "Generating the register map (registers.hpp, register_file.hpp, nf_regmap_pkg.sv, nf_regs.sv, nf_regs_wiring.svh)"
  VERBATIM)
add_custom_target(nf_regmap_gen ALL DEPENDS ${NF_REGMAP_STAMP})

add_library(nf_regmap INTERFACE)
add_library(nf::regmap ALIAS nf_regmap)
target_include_directories(nf_regmap INTERFACE ${NF_REGMAP_GEN_DIR})
add_dependencies(nf_regmap nf_regmap_gen)

# The committed copies: docs/registers.md, and the generated RTL in rtl/top/generated/ for the FPGA
# team's vendor flow (which reads rtl/ without running CMake; the build itself uses its own copies).
set(NF_REGMAP_COMMITTED_PKG ${PROJECT_SOURCE_DIR}/rtl/top/generated/nf_regmap_pkg.sv)
set(NF_REGMAP_COMMITTED_REGS ${PROJECT_SOURCE_DIR}/rtl/top/generated/nf_regs.sv)
set(NF_REGMAP_COMMITTED_WIRING ${PROJECT_SOURCE_DIR}/rtl/top/generated/nf_regs_wiring.svh)
add_custom_target(registers_doc
  COMMAND ${Python3_EXECUTABLE} ${NF_REGMAP_SCRIPT} --json ${NF_REGMAP_JSON} --doc ${NF_REGMAP_DOC}
          --pkg ${NF_REGMAP_COMMITTED_PKG} --regs ${NF_REGMAP_COMMITTED_REGS} --wiring ${NF_REGMAP_COMMITTED_WIRING}
  DEPENDS ${NF_REGMAP_JSON} ${NF_REGMAP_SCRIPT} ${NF_REGMAP_TEMPLATES}
  COMMENT "Writing docs/registers.md and rtl/top/generated/ from rtl/top/regmap.json" VERBATIM)

if(NF_BUILD_TESTS)
  add_test(NAME regmap.docs_current
           COMMAND ${CMAKE_COMMAND} -DPYTHON=${Python3_EXECUTABLE} -DSCRIPT=${NF_REGMAP_SCRIPT}
                   -DJSON=${NF_REGMAP_JSON} -DDOC=${NF_REGMAP_DOC}
                   -DPKG=${NF_REGMAP_COMMITTED_PKG} -DREGS=${NF_REGMAP_COMMITTED_REGS}
                   -DWIRING=${NF_REGMAP_COMMITTED_WIRING}
                   -DTMP=${CMAKE_CURRENT_BINARY_DIR}/regmap_docs_check
                   -P ${PROJECT_SOURCE_DIR}/tests/regmap/docs_current.cmake)
  set_tests_properties(regmap.docs_current PROPERTIES LABELS unit TIMEOUT 30)

  # Each broken map is a small patch on the live map (tests/regmap/bad_*.json: {"expect": <regex>,
  # "patch": [edits]}, gen_regmap.py --patch): it must be refused with exit 2 and that message.
  file(GLOB bad_maps CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/tests/regmap/bad_*.json)
  foreach(bad IN LISTS bad_maps)
    get_filename_component(stem ${bad} NAME_WE)
    file(READ ${bad} bad_text)
    string(JSON expect GET "${bad_text}" expect)
    add_test(NAME regmap.reject_bad_input.${stem}
             COMMAND ${CMAKE_COMMAND} -DPYTHON=${Python3_EXECUTABLE} -DSCRIPT=${NF_REGMAP_SCRIPT}
                     -DJSON=${NF_REGMAP_JSON} -DPATCH=${bad} -DEXPECT=${expect}
                     -P ${PROJECT_SOURCE_DIR}/tests/regmap/reject.cmake)
    set_tests_properties(regmap.reject_bad_input.${stem} PROPERTIES LABELS unit TIMEOUT 30)
  endforeach()

  if(NF_BUILD_RTL)
    # The generated RTL under the three tools, as every hand-written RTL file. nf_regs stands alone;
    # the package has no module, so it is checked with nf_regs (a package alone is no lint top).
    add_test(NAME regmap.lint.verilator
             COMMAND ${VERILATOR_BIN} --lint-only -Wall --top-module nf_regs ${NF_REGMAP_PKG_SV} ${NF_REGS_SV})
    add_test(NAME regmap.lint.icarus
             COMMAND ${NF_IVERILOG} -g2012 -Wall -s nf_regs -o ${CMAKE_CURRENT_BINARY_DIR}/nf_regs.vvp
                     ${NF_REGMAP_PKG_SV} ${NF_REGS_SV})
    add_test(NAME regmap.lint.yosys
             COMMAND ${NF_YOSYS} -q -p "read_verilog -sv ${NF_REGMAP_PKG_SV} ${NF_REGS_SV}; synth -flatten -top nf_regs; check -assert")
    set_tests_properties(regmap.lint.verilator regmap.lint.icarus regmap.lint.yosys PROPERTIES
                         LABELS "rtl;lint" TIMEOUT 300 FAIL_REGULAR_EXPRESSION "[Ww]arning|[Ss]orry|[Ee]rror|ERROR"
                         REQUIRED_FILES "${NF_REGMAP_PKG_SV};${NF_REGS_SV}")
  endif()
endif()
