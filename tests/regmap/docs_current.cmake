# regmap.docs_current: docs/registers.md must be what the generator writes from the json now.
execute_process(COMMAND ${PYTHON} ${SCRIPT} --json ${JSON} --doc ${TMP} RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "gen_regmap.py failed (${rc})")
endif()
file(READ ${TMP} fresh)
file(READ ${DOC} committed)
if(NOT fresh STREQUAL committed)
  message(FATAL_ERROR "docs/registers.md is stale against rtl/top/regmap.json; refresh it with\n"
                      "  cmake --build --preset ci --target registers_doc\n(fresh copy: ${TMP})")
endif()
message(STATUS "docs/registers.md is current")
