# GoogleTest suites, mirrored on the source tree. Labels: unit (fast, deterministic), slow.
add_subdirectory(dsp)
add_subdirectory(hls)
add_subdirectory(refmodel)
add_subdirectory(sim)
add_subdirectory(apps)
add_subdirectory(interop)
if(NF_BUILD_RTL)
  add_subdirectory(testbench)
endif()

# The protocol decoders under libFuzzer for a bounded time (a clang build of its own, build/fuzz).
find_program(NF_CLANGXX clang++ REQUIRED)
add_test(NAME fuzz.protocol_decoders COMMAND ${PROJECT_SOURCE_DIR}/scripts/fuzz --seconds 10 --no-bootstrap)
set_tests_properties(fuzz.protocol_decoders PROPERTIES LABELS "fuzz;slow" TIMEOUT 900)
