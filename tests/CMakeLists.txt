# GoogleTest suites, mirrored on the source tree. Labels: unit (fast, deterministic), slow.
add_subdirectory(dsp)
add_subdirectory(refmodel)
add_subdirectory(sim)
add_subdirectory(apps)
