# The FPGA flow: one registration per RTL block gives it everything CI and the FPGA team need.
# See docs/fpga-flow.md for the whole recipe (refmodel, hls, rtl, testbench).
#
#   nf_rtl_block(<name> TOP <module> SOURCES <file.sv>... [PACKAGES <pkg.sv>...]
#                [VERILATOR_ARGS <arg>...] [OPT_FAST <flag>...] [NO_RESOURCES] [CHECKS_ONLY] [SYSTEMC] [XC7_CHECK])
#     SOURCES are every file of the block, shared submodules (rtl/common/...) included; one module
#     per file, the file named after the module. It creates:
#       - nf_rtl_<name> (alias nf::rtl_<name>): static library with the Verilated model V<TOP>
#         (FST tracing compiled in, switched on at run time by the testbench). The Verilated C++ does
#         not get nf::options, and its headers reach consumers as system headers, so the project's
#         warnings-as-errors never apply to generated code;
#       - CTest `rtl.lint.<module>` per file: verilator --lint-only -Wall (labels rtl, lint);
#       - CTest `rtl.icarus.<module>` per file: iverilog -g2012, any warning fails (labels rtl, lint);
#       - CTest `rtl.yosys.<name>`: Yosys read_verilog -sv + a flattened generic `synth` + check -assert,
#         any warning fails (labels rtl, lint); with XC7_CHECK (the top, which holds every block)
#         `synth_xilinx -family xc7` instead (2-3 times the time: the xc7 mapping of every block is
#         checked once, in the top, and counted by the `resources` target);
#       - an entry in the `resources` target (xc7 cell counts, iCE40 Fmax -> docs/resources.md),
#         unless NO_RESOURCES.
#     A file shared by several blocks is linted and compiled once. CHECKS_ONLY: only the lint, Icarus
#     and Yosys tests (a shared module with no testbench of its own yet), no Verilated library.
#     INCLUDES: folders of `included files (-I for Verilator, Icarus and Yosys; e.g. the generated
#     nf_regs_wiring.svh's NF_REGS_INCLUDE_DIR). The folder of every source is one already (e.g.
#     rtl/serial/nf_frame_scan.svh, which nf_frame_engine includes).
#     PACKAGES: SystemVerilog packages the sources import (e.g. the generated nf_regmap_pkg.sv): read
#     first by every tool, and put before each file of the block in its lint and Icarus tests (the
#     tools do not find a package through -y); they get no per-file test of their own here.
#     OPT_FAST: the C++ compiler flags of the model's fast path (verilate()'s OPT_FAST; its default
#     otherwise), e.g. -O3 for a model that also runs long simulations.
#     SYSTEMC: also nf_rtl_<name>_sc (alias nf::rtl_<name>_sc), the same model Verilated for SystemC
#     (verilate(... SYSTEMC ...), PREFIX V<TOP>_sc, sc_in/sc_out ports, linked with libsystemc),
#     for the virtual platform. The C++ models share one Verilator run-time (nf_verilated_runtime,
#     compiled once, not once per block: about 20 s of CPU each); a SystemC-mode library keeps its
#     own (link one of those into a program, not two).
#
#   nf_rtl_resources(<name> TOP <module> SOURCES <file.sv>...)
#     Only an entry in the `resources` report (e.g. a block's core on its own, for comparison);
#     nf_rtl_block calls it for the block itself.
#
#   nf_rtl_testbench(<name> BLOCK <block> SOURCES <file.cpp>... [LIBS <lib>...] [ARGS <arg>...]
#                    [LABELS <label>...] [TIMEOUT <s>])
#     A Verilator testbench executable on testbench/common (nf::tb) and the block's model, and a CTest
#     test `rtl.tb.<name>` running it (labels rtl + LABELS). The seed comes from NF_SEED in the
#     environment (scripts/test exports a new one per run) or from --seed in ARGS.
#     It also registers `rtl.tb.<name>.selfcheck`: the same program with --inject-mismatch, which
#     must report a mismatch (proof that the scoreboard can fail). With NF_COVERAGE (the coverage
#     preset) the block is Verilated with --coverage and the run writes <name>.coverage.dat.
#
#   nf_rtl_formal(<name> TOP <module> SOURCES <file.sv>... [PARAMS <P=V>...] [MAXSTEPS <k>]
#                 [ENGINE sat|smtbmc] [SELFCHECKS <define>...] [REPORT_ONLY] [TIMEOUT <s>])
#     A formal proof of the asserts under `ifdef FORMAL in SOURCES (and their assumes), by
#     formal/nf_formal.py: Yosys `sat -tempinduct` (ENGINE sat, the default; smtbmc: yosys-smtbmc
#     with z3), a bounded check from reset and k-induction up to MAXSTEPS (default 20) steps
#     (docs/formal.md). PARAMS override the top's parameters. It creates:
#       - CTest `formal.<name>`: the proof must close (labels formal, rtl);
#       - CTest `formal.<name>.selfcheck.<tag>` per SELFCHECKS define (tag: the define without
#         NF_SELFCHECK_, lower case): the same proof with a deliberately broken property or block,
#         which must give a counterexample from reset;
#       - CTest `formal.<name>.lint`: verilator --lint-only -Wall -DFORMAL of the same sources (the
#         properties must lint as the RTL does; Icarus and Yosys synthesis never see them);
#       - an entry in the `formal-report` target, which runs every proof and writes docs/formal.md.
#     REPORT_ONLY: only the report entry (a proof too slow for CI's budget; the report says so).
#
#   nf_hls_csim(<kernel> SOURCES <k.cpp> <test.cpp>... [LIBS <lib>...] [LABELS <label>...])
#     The HLS kernel's C-simulation test built on the host with hls/include types, and a CTest test
#     `hls.csim.<kernel>` (labels hls + LABELS). Exit code 0 means the kernel matched its refmodel.
#
# The `resources` target (not part of `all`: it runs Yosys and nextpnr for a minute or more per block)
# regenerates docs/resources.md as a whole from every registered block (xc7 cell counts and logic
# depth, iCE40 cell counts and Fmax estimate):
#     cmake --build --preset ci --target resources
# The `lint` target runs the lint, Icarus and Yosys tests (CTest label lint) of every block:
#     cmake --build --preset ci --target lint

include_guard(GLOBAL)

if(NF_BUILD_RTL)
  find_package(verilator 5.006 REQUIRED HINTS $ENV{VERILATOR_ROOT})
  find_package(Python3 REQUIRED COMPONENTS Interpreter)
  find_program(NF_IVERILOG iverilog REQUIRED)
  find_program(NF_YOSYS yosys REQUIRED)
  find_program(NF_NEXTPNR_ICE40 nextpnr-ice40 REQUIRED)
  # The formal proofs' second engine (formal/nf_formal.py --engine smtbmc).
  find_program(NF_YOSYS_SMTBMC yosys-smtbmc REQUIRED)
  find_program(NF_Z3 z3 REQUIRED)
endif()

set(NF_SYNTH_REPORT ${PROJECT_SOURCE_DIR}/constraints/synth/nf_synth_report.py)

# The resource report's xc7 logic-depth walker on hand-made netlists with known answers (no Yosys:
# a fast unit test, unlike the `resources` target it serves).
if(NF_BUILD_TESTS)
  find_package(Python3 REQUIRED COMPONENTS Interpreter)
  add_test(NAME synth.depth_walker
           COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tests/synth/depth_test.py --script ${NF_SYNTH_REPORT})
  set_tests_properties(synth.depth_walker PROPERTIES LABELS unit TIMEOUT 30)
endif()

# Verilated C++ without debug information (-g0 after the build type's -g): generated code nobody
# steps through, whose debug information is most of its compile time (the top's FST trace file:
# 70 s of CPU with -g, 4.7 s without; its evaluation files 20 % less). A model to debug is
# Verilated with --debug by hand.
function(nf_verilated_no_debug_info lib)
  target_compile_options(${lib} PRIVATE -g0)
endfunction()

# The Verilator run-time (verilated.cpp, verilated_fst_c.cpp, verilated_threads.cpp) that verilate()
# adds to every library it makes, compiled once for all the C++-mode models: they are all Verilated
# with the same switches (FST tracing, no coverage, no SystemC, one thread), which the definitions
# below repeat. A library Verilated otherwise keeps the run-time verilate() gave it.
function(nf_share_verilator_runtime lib)
  foreach(property VERILATOR_COVERAGE VERILATOR_SYSTEMC VERILATOR_TRACE_VCD)
    get_target_property(flag ${lib} ${property})
    if(flag)
      return()
    endif()
  endforeach()
  set(inc ${VERILATOR_ROOT}/include)
  if(NOT TARGET nf_verilated_runtime)
    add_library(nf_verilated_runtime STATIC ${inc}/verilated.cpp ${inc}/verilated_fst_c.cpp ${inc}/verilated_threads.cpp)
    target_include_directories(nf_verilated_runtime SYSTEM PUBLIC ${inc} ${inc}/vltstd)
    target_compile_definitions(nf_verilated_runtime PRIVATE VM_COVERAGE=0 VM_SC=0 VM_TRACE=1 VM_TRACE_VCD=0
                                                            VM_TRACE_FST=1)
    target_link_libraries(nf_verilated_runtime PUBLIC Threads::Threads z)
    nf_verilated_no_debug_info(nf_verilated_runtime)
  endif()
  get_target_property(srcs ${lib} SOURCES)
  list(FILTER srcs EXCLUDE REGEX "^${inc}/verilated(_fst_c|_threads)?\\.cpp$")
  set_property(TARGET ${lib} PROPERTY SOURCES ${srcs})
  target_link_libraries(${lib} PUBLIC nf_verilated_runtime)
endfunction()

# The absolute paths of an RTL file list, and the `-y <dir>` arguments of their folders.
# Every folder under the calling directory that has a CMakeLists.txt, in name order (one folder per
# block: a new block is its folder, nothing to register here); EXCEPT names folders added elsewhere.
function(nf_add_block_subdirectories)
  cmake_parse_arguments(ARG "" "" "EXCEPT" ${ARGN})
  file(GLOB children LIST_DIRECTORIES true CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*/CMakeLists.txt)
  list(SORT children)
  foreach(c IN LISTS children)
    get_filename_component(dir ${c} DIRECTORY)
    get_filename_component(leaf ${dir} NAME)
    if(NOT leaf IN_LIST ARG_EXCEPT)
      add_subdirectory(${leaf})
    endif()
  endforeach()
endfunction()

function(_nf_rtl_sources out_sources out_ydirs)
  set(sources "")
  set(dirs "")
  foreach(src IN LISTS ARGN)
    get_filename_component(abs "${src}" ABSOLUTE)
    list(APPEND sources "${abs}")
    get_filename_component(dir "${abs}" DIRECTORY)
    list(APPEND dirs "${dir}")
  endforeach()
  list(REMOVE_DUPLICATES dirs)
  set(ydirs "")
  foreach(dir IN LISTS dirs)
    list(APPEND ydirs -y "${dir}")
  endforeach()
  set(${out_sources} ${sources} PARENT_SCOPE)
  set(${out_ydirs} ${ydirs} PARENT_SCOPE)
endfunction()

function(nf_rtl_block name)
  cmake_parse_arguments(ARG "NO_RESOURCES;CHECKS_ONLY;SYSTEMC;XC7_CHECK" "TOP" "SOURCES;PACKAGES;INCLUDES;VERILATOR_ARGS;OPT_FAST"
                        ${ARGN})
  set(opt_fast "")
  if(ARG_OPT_FAST)
    set(opt_fast OPT_FAST ${ARG_OPT_FAST})
  endif()
  if(NOT ARG_TOP OR NOT ARG_SOURCES)
    message(FATAL_ERROR "nf_rtl_block(${name}): TOP and SOURCES are required")
  endif()
  if(NOT NF_BUILD_RTL)
    message(FATAL_ERROR "nf_rtl_block(${name}) needs NF_BUILD_RTL=ON")
  endif()
  _nf_rtl_sources(sources ydirs ${ARG_SOURCES})
  foreach(src IN LISTS sources)
    get_filename_component(dir "${src}" DIRECTORY)
    list(APPEND ARG_INCLUDES "${dir}")
  endforeach()
  list(REMOVE_DUPLICATES ARG_INCLUDES)
  set_property(GLOBAL PROPERTY NF_RTL_MODULE_${name} ${ARG_TOP})  # the block's top module, by block name
  set(incs "")
  foreach(dir IN LISTS ARG_INCLUDES)
    list(APPEND incs "-I${dir}")
  endforeach()
  set(pkgs "")
  foreach(src IN LISTS ARG_PACKAGES)
    get_filename_component(abs "${src}" ABSOLUTE)
    list(APPEND pkgs "${abs}")
  endforeach()

  # The Verilated model, as its own library so the testbench (which gets nf::options) links it.
  if(NOT ARG_CHECKS_ONLY)
    set(lib nf_rtl_${name})
    add_library(${lib} STATIC)
    add_library(nf::rtl_${name} ALIAS ${lib})
    # The coverage build (docs/coverage.md): line and toggle counts in every block's model but the
    # top's (the virtual platform runs it for 10^8 clocks; its blocks have testbenches of their own).
    set(coverage "")
    if(NF_COVERAGE AND NOT name STREQUAL "top")
      set(coverage COVERAGE)
    endif()
    verilate(${lib} TRACE_FST ${coverage} PREFIX V${ARG_TOP} TOP_MODULE ${ARG_TOP} SOURCES ${pkgs} ${sources}
             VERILATOR_ARGS ${ydirs} ${incs} -Wno-fatal --x-assign unique --x-initial unique ${ARG_VERILATOR_ARGS}
             ${opt_fast})
    # verilate() lists the generated C++ files at configure time: re-configure when the RTL changes,
    # or an edit that adds a generated file (a constant pool, a split) fails to link incrementally.
    set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${sources})
    target_link_libraries(${lib} PUBLIC Threads::Threads)
    nf_verilated_no_debug_info(${lib})
    nf_share_verilator_runtime(${lib})
    get_target_property(vinc ${lib} INCLUDE_DIRECTORIES)
    target_include_directories(${lib} SYSTEM INTERFACE ${vinc})
  endif()
  if(ARG_SYSTEMC AND NOT ARG_CHECKS_ONLY)
    set(sclib nf_rtl_${name}_sc)
    add_library(${sclib} STATIC)
    add_library(nf::rtl_${name}_sc ALIAS ${sclib})
    verilate(${sclib} SYSTEMC TRACE_FST PREFIX V${ARG_TOP}_sc TOP_MODULE ${ARG_TOP} SOURCES ${pkgs} ${sources}
             VERILATOR_ARGS ${ydirs} ${incs} -Wno-fatal --x-assign unique --x-initial unique ${ARG_VERILATOR_ARGS}
             ${opt_fast})
    verilator_link_systemc(${sclib})
    target_link_libraries(${sclib} PUBLIC Threads::Threads)
    nf_verilated_no_debug_info(${sclib})
    get_target_property(vinc ${sclib} INCLUDE_DIRECTORIES)
    target_include_directories(${sclib} SYSTEM INTERFACE ${vinc})
  endif()

  # Lint and Icarus, once per file.
  get_property(done GLOBAL PROPERTY NF_RTL_CHECKED_FILES)
  foreach(abs IN LISTS sources)
    if(abs IN_LIST done)
      continue()
    endif()
    set_property(GLOBAL APPEND PROPERTY NF_RTL_CHECKED_FILES "${abs}")
    get_filename_component(module "${abs}" NAME_WE)
    add_test(NAME rtl.lint.${module}
             COMMAND ${VERILATOR_BIN} --lint-only -Wall --top-module ${module} ${ydirs} ${incs} ${pkgs} "${abs}")
    add_test(NAME rtl.icarus.${module}
             COMMAND ${NF_IVERILOG} -g2012 -Wall -Y .sv ${ydirs} ${incs} -s ${module}
                     -o ${CMAKE_CURRENT_BINARY_DIR}/${module}.vvp ${pkgs} "${abs}")
    # Icarus prints what it does not support as "sorry: ..." and carries on: that fails too.
    set_tests_properties(rtl.lint.${module} rtl.icarus.${module} PROPERTIES
                         LABELS "rtl;lint" TIMEOUT 60 FAIL_REGULAR_EXPRESSION "[Ww]arning|[Ss]orry|[Ee]rror")
  endforeach()

  # Yosys: the subset it reads, and a clean synthesis (no multiple drivers, no loops, no warnings).
  list(JOIN pkgs " " pkg_files)
  list(JOIN sources " " src_files)
  list(JOIN incs " " inc_flags)
  string(STRIP "${inc_flags} ${pkg_files} ${src_files}" files)
  set(synth "synth -flatten")
  if(ARG_XC7_CHECK)
    set(synth "synth_xilinx -family xc7 -flatten -noiopad")
  endif()
  add_test(NAME rtl.yosys.${name}
           COMMAND ${NF_YOSYS} -q -p "read_verilog -sv ${files}; ${synth} -top ${ARG_TOP}; check -assert")
  set_tests_properties(rtl.yosys.${name} PROPERTIES LABELS "rtl;lint" TIMEOUT 300
                       FAIL_REGULAR_EXPRESSION "[Ww]arning|ERROR")

  if(NOT ARG_NO_RESOURCES)
    nf_rtl_resources(${name} TOP ${ARG_TOP} SOURCES ${pkgs} ${sources} INCLUDES ${ARG_INCLUDES})
  endif()
endfunction()

function(nf_rtl_resources name)
  cmake_parse_arguments(ARG "" "TOP" "SOURCES;INCLUDES" ${ARGN})
  set(sources "")
  foreach(src IN LISTS ARG_SOURCES)
    get_filename_component(abs "${src}" ABSOLUTE)
    list(APPEND sources "${abs}")
  endforeach()
  set_property(GLOBAL APPEND PROPERTY NF_RTL_BLOCKS ${name})
  set_property(GLOBAL PROPERTY NF_RTL_BLOCK_${name}_TOP ${ARG_TOP})
  set_property(GLOBAL PROPERTY NF_RTL_BLOCK_${name}_SOURCES ${sources})
  set_property(GLOBAL PROPERTY NF_RTL_BLOCK_${name}_INCLUDES ${ARG_INCLUDES})
endfunction()

function(nf_rtl_testbench name)
  cmake_parse_arguments(ARG "" "BLOCK;TIMEOUT" "SOURCES;LIBS;ARGS;LABELS" ${ARGN})
  # The coverage report's list of blocks and their testbenches (scripts/coverage_report.py --testbench).
  get_property(top GLOBAL PROPERTY NF_RTL_MODULE_${ARG_BLOCK})
  if(NOT top)
    message(FATAL_ERROR "nf_rtl_testbench(${name}): BLOCK ${ARG_BLOCK} is not an nf_rtl_block()")
  endif()
  if(NOT ARG_BLOCK STREQUAL "top")
    set_property(GLOBAL APPEND PROPERTY NF_RTL_TESTBENCHES "${name}=${top}")
  endif()
  if(NOT ARG_TIMEOUT)
    set(ARG_TIMEOUT 300)
  endif()
  if(NF_COVERAGE)
    math(EXPR ARG_TIMEOUT "${ARG_TIMEOUT} * 4")  # instrumented at -O1: several times slower
  endif()
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE nf::rtl_${ARG_BLOCK} nf::tb ${ARG_LIBS} nf::options)
  if(NF_COVERAGE AND NOT ARG_BLOCK STREQUAL "top")
    # testbench.hpp writes <name>.coverage.dat (docs/coverage.md).
    target_compile_definitions(${name} PRIVATE NF_VERILATOR_COVERAGE=1)
  endif()
  add_test(NAME rtl.tb.${name} COMMAND ${name} ${ARG_ARGS})
  set_tests_properties(rtl.tb.${name} PROPERTIES LABELS "rtl;${ARG_LABELS}" TIMEOUT ${ARG_TIMEOUT})
  # The scoreboard must be able to fail: with one prediction corrupted on purpose (check 1000), the
  # testbench has to report exactly that mismatch in its verdict line.
  add_test(NAME rtl.tb.${name}.selfcheck COMMAND ${name} ${ARG_ARGS} --inject-mismatch 1000 --samples 2000)
  # 120 s: a selfcheck runs the directed cases whole (tb_serial_port: 12 s of CPU, 40 s under load).
  set_tests_properties(rtl.tb.${name}.selfcheck PROPERTIES LABELS "rtl;${ARG_LABELS}" TIMEOUT 120
                       PASS_REGULAR_EXPRESSION "FAIL: 1 mismatch in [0-9]+ checks, first at check 1000 ")
endfunction()

function(nf_hls_csim kernel)
  cmake_parse_arguments(ARG "" "TIMEOUT" "SOURCES;LIBS;LABELS" ${ARGN})
  if(NOT ARG_TIMEOUT)
    set(ARG_TIMEOUT 300)
  endif()
  set(exe hls_csim_${kernel})
  add_executable(${exe} ${ARG_SOURCES})
  target_link_libraries(${exe} PRIVATE nf::hls_types ${ARG_LIBS} nf::options)
  # The kernel's #pragma HLS lines and loop labels are for the vendor tool; the host compiler ignores them.
  target_compile_options(${exe} PRIVATE -Wno-unknown-pragmas -Wno-unused-label)
  add_test(NAME hls.csim.${kernel} COMMAND ${exe})
  set_tests_properties(hls.csim.${kernel} PROPERTIES LABELS "hls;${ARG_LABELS}" TIMEOUT ${ARG_TIMEOUT})
endfunction()

set(NF_FORMAL_SCRIPT ${PROJECT_SOURCE_DIR}/formal/nf_formal.py)

function(nf_rtl_formal name)
  cmake_parse_arguments(ARG "REPORT_ONLY" "TOP;MAXSTEPS;TIMEOUT;ENGINE" "SOURCES;PARAMS;SELFCHECKS" ${ARGN})
  if(NOT ARG_TOP OR NOT ARG_SOURCES)
    message(FATAL_ERROR "nf_rtl_formal(${name}): TOP and SOURCES are required")
  endif()
  if(NOT ARG_MAXSTEPS)
    set(ARG_MAXSTEPS 20)
  endif()
  if(NOT ARG_TIMEOUT)
    set(ARG_TIMEOUT 120)
  endif()
  if(NOT ARG_ENGINE)
    set(ARG_ENGINE sat)
  endif()
  _nf_rtl_sources(sources ydirs ${ARG_SOURCES})
  set(params "")
  set(vparams "")
  foreach(p IN LISTS ARG_PARAMS)
    list(APPEND params --param ${p})
    list(APPEND vparams -G${p})
  endforeach()
  set(work ${PROJECT_BINARY_DIR}/formal/${name})
  set(prove ${Python3_EXECUTABLE} ${NF_FORMAL_SCRIPT} prove --top ${ARG_TOP} --maxsteps ${ARG_MAXSTEPS} ${params}
            --engine ${ARG_ENGINE} --workdir ${work})
  set(json ${PROJECT_BINARY_DIR}/formal/${name}.json)
  set_property(GLOBAL APPEND PROPERTY NF_FORMAL_PROOFS ${name})
  set_property(GLOBAL PROPERTY NF_FORMAL_${name}_COMMAND ${prove} --name ${name} --json ${json} ${sources})
  set_property(GLOBAL PROPERTY NF_FORMAL_${name}_JSON ${json})
  set_property(GLOBAL PROPERTY NF_FORMAL_${name}_SOURCES ${sources})
  set(checks "")
  foreach(def IN LISTS ARG_SELFCHECKS)
    string(REPLACE "NF_SELFCHECK_" "" tag "${def}")
    string(TOLOWER "${tag}" tag)
    set(sjson ${PROJECT_BINARY_DIR}/formal/${name}.selfcheck.${tag}.json)
    set_property(GLOBAL APPEND PROPERTY NF_FORMAL_PROOFS ${name}.selfcheck.${tag})
    set_property(GLOBAL PROPERTY NF_FORMAL_${name}.selfcheck.${tag}_COMMAND
                 ${prove} --name ${name}.selfcheck.${tag} --expect-fail --define ${def} --json ${sjson} ${sources})
    set_property(GLOBAL PROPERTY NF_FORMAL_${name}.selfcheck.${tag}_JSON ${sjson})
    set_property(GLOBAL PROPERTY NF_FORMAL_${name}.selfcheck.${tag}_SOURCES ${sources})
    list(APPEND checks ${tag})
  endforeach()
  if(ARG_REPORT_ONLY OR NOT NF_BUILD_TESTS)
    return()
  endif()
  get_property(cmd GLOBAL PROPERTY NF_FORMAL_${name}_COMMAND)
  add_test(NAME formal.${name} COMMAND ${cmd})
  set_tests_properties(formal.${name} PROPERTIES LABELS "formal;rtl" TIMEOUT ${ARG_TIMEOUT}
                       PASS_REGULAR_EXPRESSION "^PASS: ${name} proven for all time")
  foreach(tag IN LISTS checks)
    get_property(cmd GLOBAL PROPERTY NF_FORMAL_${name}.selfcheck.${tag}_COMMAND)
    add_test(NAME formal.${name}.selfcheck.${tag} COMMAND ${cmd})
    set_tests_properties(formal.${name}.selfcheck.${tag} PROPERTIES LABELS "formal;rtl" TIMEOUT ${ARG_TIMEOUT}
                         PASS_REGULAR_EXPRESSION "^PASS: ${name}.selfcheck.${tag} fails as it must")
  endforeach()
  add_test(NAME formal.${name}.lint
           COMMAND ${VERILATOR_BIN} --lint-only -Wall -DFORMAL --top-module ${ARG_TOP} ${vparams} ${ydirs} ${sources})
  set_tests_properties(formal.${name}.lint PROPERTIES LABELS "formal;rtl;lint" TIMEOUT 60
                       FAIL_REGULAR_EXPRESSION "[Ww]arning|[Ee]rror")
endfunction()

# The `formal-report` target: every proof (REPORT_ONLY ones too) with its selfchecks, one after
# the other, then docs/formal.md from their figures.
function(_nf_formal_report_target)
  get_property(proofs GLOBAL PROPERTY NF_FORMAL_PROOFS)
  if(NOT proofs)
    return()
  endif()
  set(jsons "")
  set(steps "")
  foreach(p IN LISTS proofs)
    get_property(cmd GLOBAL PROPERTY NF_FORMAL_${p}_COMMAND)
    get_property(json GLOBAL PROPERTY NF_FORMAL_${p}_JSON)
    get_property(sources GLOBAL PROPERTY NF_FORMAL_${p}_SOURCES)
    # --report: a proof that fails still writes its figures and exits 0; the report shows its verdict.
    add_custom_command(OUTPUT ${json} COMMAND ${cmd} --report DEPENDS ${sources} ${NF_FORMAL_SCRIPT}
                       COMMENT "Formal: ${p}" VERBATIM)
    list(APPEND jsons ${json})
  endforeach()
  add_custom_target(formal-report
    COMMAND ${Python3_EXECUTABLE} ${NF_FORMAL_SCRIPT} doc --out ${PROJECT_SOURCE_DIR}/docs/formal.md
            --root ${PROJECT_SOURCE_DIR} --header ${PROJECT_SOURCE_DIR}/formal/formal_header.md ${jsons}
    DEPENDS ${jsons} ${NF_FORMAL_SCRIPT} ${PROJECT_SOURCE_DIR}/formal/formal_header.md
    COMMENT "Writing docs/formal.md" VERBATIM)
endfunction()

# Called once at the end of the top-level CMakeLists.txt (deferred), when every block is registered.
function(_nf_rtl_resources_target)
  if(NF_BUILD_RTL AND NOT TARGET lint)
    add_custom_target(lint
      COMMAND ${CMAKE_CTEST_COMMAND} -L lint --output-on-failure
      WORKING_DIRECTORY ${PROJECT_BINARY_DIR}
      COMMENT "RTL lint (verilator --lint-only -Wall), Icarus and Yosys checks" VERBATIM)
  endif()
  get_property(blocks GLOBAL PROPERTY NF_RTL_BLOCKS)
  set(jsons "")
  foreach(name IN LISTS blocks)
    get_property(top GLOBAL PROPERTY NF_RTL_BLOCK_${name}_TOP)
    get_property(sources GLOBAL PROPERTY NF_RTL_BLOCK_${name}_SOURCES)
    get_property(includes GLOBAL PROPERTY NF_RTL_BLOCK_${name}_INCLUDES)
    set(include_args "")
    foreach(dir IN LISTS includes)
      list(APPEND include_args --include ${dir})
    endforeach()
    set(json ${PROJECT_BINARY_DIR}/resources/${name}.json)
    add_custom_command(OUTPUT ${json}
      COMMAND ${Python3_EXECUTABLE} ${NF_SYNTH_REPORT} block --name ${name} --top ${top}
              --workdir ${PROJECT_BINARY_DIR}/resources/${name} --out ${json}
              --root ${PROJECT_SOURCE_DIR} ${include_args} ${sources}
      DEPENDS ${sources} ${NF_SYNTH_REPORT}
      COMMENT "Synthesizing ${name} (Yosys xc7 + iCE40, nextpnr-ice40 HX8K)" VERBATIM)
    list(APPEND jsons ${json})
  endforeach()
  if(NOT jsons)
    return()
  endif()
  add_custom_target(resources
    COMMAND ${Python3_EXECUTABLE} ${NF_SYNTH_REPORT} doc --out ${PROJECT_SOURCE_DIR}/docs/resources.md ${jsons}
    DEPENDS ${jsons} ${NF_SYNTH_REPORT}
    COMMENT "Writing docs/resources.md" VERBATIM)
endfunction()
cmake_language(DEFER DIRECTORY ${PROJECT_SOURCE_DIR} CALL _nf_rtl_resources_target)
cmake_language(DEFER DIRECTORY ${PROJECT_SOURCE_DIR} CALL _nf_formal_report_target)
