# Interop: real NMEA 0183 clients read the heading sentence of a real simulated run (the firmware
# on the model FPGA, `northfinder simulate --host-log`): gpsd 3.22 through gpsfake, and Signal K's
# parser (npm, tests/interop/package-lock.json). scripts/bootstrap installs both, so a missing
# client, Node.js or npm package makes its test fail, never skip. A few seconds each.
find_program(NF_NODE node)
if(NOT NF_NODE)
  set(NF_NODE node)  # not found: the tests fail with "Unable to find executable"
endif()
set(nf_interop_args --northfinder $<TARGET_FILE:northfinder> --scenario-dir ${PROJECT_SOURCE_DIR}/sim/scenarios)

# gpsd: each talker it reads gives ATT.heading; HE is dropped whole; an empty HDT gives no heading.
foreach(talker IN ITEMS HC GP IN GN)
  add_test(NAME interop.gpsd.${talker}
           COMMAND ${NF_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/gpsd_reads_hdt.js ${nf_interop_args} --talker ${talker})
endforeach()
add_test(NAME interop.gpsd.HE_dropped
         COMMAND ${NF_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/gpsd_reads_hdt.js ${nf_interop_args} --talker HE)
add_test(NAME interop.gpsd.fault_HC
         COMMAND ${NF_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/gpsd_reads_hdt.js ${nf_interop_args} --talker HC --fault)
# Signal K: navigation.headingTrue from $HEHDT, the default talker; none from an empty one.
add_test(NAME interop.signalk.HE
         COMMAND ${NF_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/signalk_reads_hdt.js ${nf_interop_args} --talker HE)
add_test(NAME interop.signalk.fault_HE
         COMMAND ${NF_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/signalk_reads_hdt.js ${nf_interop_args} --talker HE --fault)

# gpsfake runs a gpsd of its own: one at a time (two in parallel clash and fail).
set_tests_properties(interop.gpsd.HC interop.gpsd.GP interop.gpsd.IN interop.gpsd.GN interop.gpsd.HE_dropped
                     interop.gpsd.fault_HC PROPERTIES RESOURCE_LOCK gpsfake)
get_property(nf_interop_tests DIRECTORY PROPERTY TESTS)
# The exit status is the verdict (1 at any failed check, an exception's for a missing tool).
set_tests_properties(${nf_interop_tests} PROPERTIES LABELS "interop" TIMEOUT 120)
