# regmap.docs_current: docs/registers.md and the committed generated RTL (rtl/top/generated/) must be
# what the generator writes from the json now.
execute_process(COMMAND ${PYTHON} ${SCRIPT} --json ${JSON} --doc ${TMP}.md --pkg ${TMP}_pkg.sv --regs ${TMP}_regs.sv
                        --wiring ${TMP}_wiring.svh
                RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "gen_regmap.py failed (${rc})")
endif()
foreach(pair "${TMP}.md|${DOC}" "${TMP}_pkg.sv|${PKG}" "${TMP}_regs.sv|${REGS}" "${TMP}_wiring.svh|${WIRING}")
  string(REPLACE "|" ";" pair "${pair}")
  list(GET pair 0 fresh_path)
  list(GET pair 1 committed_path)
  file(READ ${fresh_path} fresh)
  file(READ ${committed_path} committed)
  if(NOT fresh STREQUAL committed)
    message(FATAL_ERROR "${committed_path} is stale against rtl/top/regmap.json; refresh it with\n"
                        "  cmake --build --preset ci --target registers_doc\n(fresh copy: ${fresh_path})")
  endif()
endforeach()
message(STATUS "docs/registers.md and rtl/top/generated/ are current")
