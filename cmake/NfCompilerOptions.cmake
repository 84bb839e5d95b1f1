# Compiler options shared by every first-party target. Link `nf::options` to get them; third-party
# and generated code (Verilator output) does not link it, so its warnings never fail the build.
add_library(nf_options INTERFACE)
add_library(nf::options ALIAS nf_options)

target_compile_options(nf_options INTERFACE
  -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor -Wold-style-cast -Wcast-align
  -Woverloaded-virtual -Wimplicit-fallthrough -Wformat=2 -Wmisleading-indentation
  -Wduplicated-cond -Wlogical-op)
if(NF_WERROR)
  target_compile_options(nf_options INTERFACE -Werror)
endif()

if(NF_COVERAGE)
  # gcov counts of every first-party object (the coverage preset, docs/coverage.md).
  target_compile_options(nf_options INTERFACE --coverage)
  target_link_options(nf_options INTERFACE --coverage)
endif()

if(NF_SANITIZE)
  set(_nf_san -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  target_compile_options(nf_options INTERFACE ${_nf_san})
  target_link_options(nf_options INTERFACE ${_nf_san})
endif()

# nf_add_gtest(<name> SOURCES ... LIBS ... [LABELS unit|slow ...] [TEST_PREFIX <prefix>])
# One GoogleTest executable, its cases discovered into CTest with the given labels; TEST_PREFIX is
# put before every discovered test name (e.g. `sim.` so that `ctest -R sim` selects a folder).
# Every such executable reuses one precompiled GoogleTest/GoogleMock header (nf_gtest_pch): parsing
# them was about 1.5 s of CPU per test file.
function(_nf_gtest_pch)
  if(TARGET nf_gtest_pch)
    return()
  endif()
  file(WRITE ${PROJECT_BINARY_DIR}/nf_gtest_pch.cpp "// The translation unit that builds the shared test PCH.\n")
  add_library(nf_gtest_pch OBJECT ${PROJECT_BINARY_DIR}/nf_gtest_pch.cpp)
  target_link_libraries(nf_gtest_pch PRIVATE GTest::gtest GTest::gmock nf::options)
  target_precompile_headers(nf_gtest_pch PRIVATE <gtest/gtest.h> <gmock/gmock.h>)
endfunction()

function(nf_add_gtest name)
  cmake_parse_arguments(ARG "" "TIMEOUT;TEST_PREFIX;RESOURCE_LOCK" "SOURCES;LIBS;LABELS" ${ARGN})
  _nf_gtest_pch()
  if(NOT ARG_LABELS)
    set(ARG_LABELS unit)
  endif()
  if(NOT ARG_TIMEOUT)
    set(ARG_TIMEOUT 120)
  endif()
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gmock GTest::gtest_main nf::options)
  target_precompile_headers(${name} REUSE_FROM nf_gtest_pch)
  set(lock "")
  if(ARG_RESOURCE_LOCK)
    set(lock RESOURCE_LOCK ${ARG_RESOURCE_LOCK})
  endif()
  gtest_discover_tests(${name} TEST_PREFIX "${ARG_TEST_PREFIX}" PROPERTIES LABELS "${ARG_LABELS}" TIMEOUT ${ARG_TIMEOUT}
                       ${lock} DISCOVERY_TIMEOUT 60)
endfunction()
