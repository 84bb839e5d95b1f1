# GoogleTest suites, mirrored on the source tree. Labels: unit (fast, deterministic), slow.
add_subdirectory(dsp)
add_subdirectory(hls)
add_subdirectory(refmodel)
add_subdirectory(sim)
add_subdirectory(apps)
if(NF_BUILD_RTL)
  add_subdirectory(testbench)
endif()
