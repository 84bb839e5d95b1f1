cmake_minimum_required(VERSION 3.25)
project(northseeker VERSION 0.1.0 LANGUAGES C CXX
        DESCRIPTION "Tilted-base single-axis rotating FOG north seeker: FPGA blocks, firmware, models")

# Debian's SystemC 2.3.4 is built as C++17; code built as C++20 does not link with it.
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(NF_WERROR "Treat compiler warnings as errors (the ci preset sets it)" OFF)
option(NF_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(NF_COVERAGE "gcov counts and Verilator line/toggle coverage (the coverage preset, docs/coverage.md)" OFF)
option(NF_BUILD_TESTS "Build the GoogleTest suites" ON)
option(NF_BUILD_BENCH "Build the Google Benchmark programs" ON)
option(NF_FUZZ "Build the libFuzzer targets (clang; the fuzz preset, scripts/fuzz)" OFF)
option(NF_BUILD_RTL "Verilate the RTL blocks, register their lint/Icarus/Yosys checks and testbenches" ON)
# The virtual platform runs the Verilated top in C++ mode inside SystemC (its "fast" engine); the top
# Verilated with SystemC ports (its "sc" engine, vp_bus_test_sc) is a second, slower proof that costs
# another full compile of the top: off by default, so CI stays well under 20 minutes.
option(NF_VP_SC_ENGINE "Also Verilate the FPGA top with SystemC ports (nf::rtl_top_sc) and test the VP's sc engine" OFF)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(NfCompilerOptions)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(nlohmann_json 3.11 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)
find_package(Threads REQUIRED)

if(NF_BUILD_TESTS)
  find_package(GTest REQUIRED)
  find_package(rapidcheck REQUIRED)
  include(GoogleTest)
  enable_testing()
endif()
# The FPGA flow functions (nf_rtl_block, nf_rtl_testbench, nf_hls_csim; docs/fpga-flow.md).
include(NfRtl)
# The register map generated from rtl/top/regmap.json (nf::regmap, NF_REGMAP_PKG_SV, NF_REGS_SV).
include(NfRegmap)
# The pin table rtl/top/pins.json (nf::pins, the committed nf_top ports, nf_board, XDC and docs table).
include(NfPins)
# The blocks' shared constants refmodel/*/*_consts.json (NF_*_PKG_SV).
include(NfConsts)

if(NF_BUILD_TESTS)
  # nf::tb, the testbench base: the Verilator testbenches and the HLS C-simulation tests use it.
  add_subdirectory(testbench/common)
endif()
add_subdirectory(refmodel)
add_subdirectory(hls)
add_subdirectory(dsp)
add_subdirectory(sim)
if(NF_BUILD_RTL)
  add_subdirectory(rtl)
  # The SystemC virtual platform (rtl fidelity of the northfinder command, docs/vp.md): built with
  # the RTL, before the app that links it.
  add_subdirectory(vp)
endif()
add_subdirectory(apps)

if(NF_BUILD_TESTS)
  add_subdirectory(tests)
  # The C++ style: every tracked source follows .clang-format (scripts/check_format).
  add_test(NAME format.clang_format COMMAND ${PROJECT_SOURCE_DIR}/scripts/check_format)
  set_tests_properties(format.clang_format PROPERTIES LABELS "lint" TIMEOUT 120)
  if(NF_BUILD_RTL)
    add_subdirectory(testbench)
  endif()
endif()
if(NF_BUILD_RTL)
  # Formal proofs of the RTL blocks' properties (docs/formal.md; CTests when NF_BUILD_TESTS).
  add_subdirectory(formal)
endif()
if(NF_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
if(NF_COVERAGE AND NF_BUILD_TESTS)
  # `cmake --build --preset coverage --target coverage`: every test but the lint, formal, virtual
  # platform (its top has no coverage), slow and selfcheck ones (a selfcheck's short run proves the
  # checker, it adds no coverage), then docs/coverage.md (docs/coverage.md says how).
  get_property(testbenches GLOBAL PROPERTY NF_RTL_TESTBENCHES)
  list(TRANSFORM testbenches PREPEND "--testbench=")
  add_custom_target(coverage
    COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/scripts/coverage_report.py --build ${PROJECT_BINARY_DIR}
            ${testbenches}
            --root ${PROJECT_SOURCE_DIR} --header ${PROJECT_SOURCE_DIR}/tests/coverage/coverage_header.md
            --out ${PROJECT_SOURCE_DIR}/docs/coverage.md
            "--ctest=-j 2 -LE lint|formal|systemc|slow|interop|browser -E selfcheck"
    WORKING_DIRECTORY ${PROJECT_BINARY_DIR}
    COMMENT "Running the tests with coverage and writing docs/coverage.md" VERBATIM)
endif()
if(NF_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
