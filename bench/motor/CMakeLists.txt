# Turn campaign of the turntable drive: every corner of the +-20 % parameter spread and the fault
# reaction times (docs/motor.md "Results"). CTest bench.motor.campaign runs it with --check: any
# turn or fault outside the acceptance fails it.
add_executable(motor_campaign motor_campaign.cpp)
target_link_libraries(motor_campaign PRIVATE nf::sim nf::options)
if(NF_BUILD_TESTS)
  add_test(NAME bench.motor.campaign COMMAND motor_campaign --check)
  set_tests_properties(bench.motor.campaign PROPERTIES LABELS "slow" TIMEOUT 300)
endif()
