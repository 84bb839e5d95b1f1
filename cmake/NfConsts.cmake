# Per-block constants: refmodel/<block>/<block>_consts.json is the one source of the numbers a block's
# refmodel, HLS kernel and RTL share (widths, tables, encodings). scripts/gen_consts.py writes from
# each json, both committed (the vendor flows read them without CMake):
#   refmodel/<block>/generated/<block>_consts.hpp   struct Consts, which the block's Traits inherit
#                                                   (the HLS kernel takes them through Traits);
#   rtl/<block>/generated/nf_<block>_pkg.sv         package nf_<block>_pkg, read before the block's
#                                                   RTL by every tool (nf_rtl_block's PACKAGES).
# Every refmodel/*/*_consts.json is taken (a new block adds its json, nothing here); each provides
# NF_<BLOCK>_PKG_SV (the json's "pkg", e.g. NF_PWM_PKG_SV), and NF_CONSTS_PKGS lists them all. Also
# the `consts_files` target (rewrites the outputs) and the CTests consts.generated_current (fails
# when a committed output is stale) and consts.reject_bad_input (tests/consts/reject_test.py).

include_guard(GLOBAL)

find_package(Python3 REQUIRED COMPONENTS Interpreter)

set(NF_CONSTS_SCRIPT ${PROJECT_SOURCE_DIR}/scripts/gen_consts.py)
file(GLOB NF_CONSTS_JSONS CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/refmodel/*/*_consts.json)
set(NF_CONSTS_PKGS "")
foreach(json IN LISTS NF_CONSTS_JSONS)
  file(READ ${json} text)
  string(JSON block ERROR_VARIABLE err GET "${text}" block)
  string(JSON pkg ERROR_VARIABLE err2 GET "${text}" pkg)
  if(err OR err2)
    message(FATAL_ERROR "${json}: 'block' and 'pkg' expected (${err}${err2})")
  endif()
  string(TOUPPER ${block} BLOCK)
  set(NF_${BLOCK}_PKG_SV ${PROJECT_SOURCE_DIR}/${pkg})
  list(APPEND NF_CONSTS_PKGS ${PROJECT_SOURCE_DIR}/${pkg})
endforeach()

add_custom_target(consts_files
  COMMAND ${Python3_EXECUTABLE} ${NF_CONSTS_SCRIPT} --json ${NF_CONSTS_JSONS}
  DEPENDS ${NF_CONSTS_JSONS} ${NF_CONSTS_SCRIPT}
  COMMENT "Writing the blocks' Consts headers and SystemVerilog packages from refmodel/*/*_consts.json" VERBATIM)

if(NF_BUILD_TESTS)
  add_test(NAME consts.generated_current
           COMMAND ${Python3_EXECUTABLE} ${NF_CONSTS_SCRIPT} --json ${NF_CONSTS_JSONS} --check)
  set_tests_properties(consts.generated_current PROPERTIES LABELS unit TIMEOUT 30)
  # Broken jsons (small patches on the live encoder one) are refused with exit 2 and a message.
  add_test(NAME consts.reject_bad_input
           COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tests/consts/reject_test.py --script ${NF_CONSTS_SCRIPT}
                   --json ${PROJECT_SOURCE_DIR}/refmodel/encoder/encoder_consts.json)
  set_tests_properties(consts.reject_bad_input PROPERTIES LABELS unit TIMEOUT 30)
endif()
