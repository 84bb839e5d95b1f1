# regmap.reject_bad_input.*: the generator must refuse the live map JSON with the edits of PATCH
# applied, with exit 2 and a message matching EXPECT.
execute_process(COMMAND ${PYTHON} ${SCRIPT} --json ${JSON} --patch ${PATCH}
                RESULT_VARIABLE rc ERROR_VARIABLE err OUTPUT_VARIABLE out)
if(NOT rc EQUAL 2)
  message(FATAL_ERROR "expected exit 2, got ${rc}; stderr:\n${err}")
endif()
if(NOT err MATCHES "${EXPECT}")
  message(FATAL_ERROR "stderr does not match '${EXPECT}':\n${err}")
endif()
message(STATUS "refused as expected: ${err}")
