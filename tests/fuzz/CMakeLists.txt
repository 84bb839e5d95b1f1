# libFuzzer targets for the protocol decoders (clang only: scripts/fuzz configures the `fuzz` preset).
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "NF_FUZZ needs clang (use scripts/fuzz or the fuzz preset)")
endif()
add_custom_target(fuzzers)
foreach(name binary_frames sentences)
  add_executable(fuzz_${name} fuzz_${name}.cpp)
  target_compile_options(fuzz_${name} PRIVATE -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all)
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_libraries(fuzz_${name} PRIVATE nf::dsp_protocol)
  add_dependencies(fuzzers fuzz_${name})
endforeach()
# The library itself is instrumented for coverage and checked by the sanitizers too.
target_compile_options(nf_dsp_protocol PRIVATE -fsanitize=fuzzer-no-link,address,undefined)
