# Tests of sim/. Test names start with `sim.` (ctest -R sim).
nf_add_gtest(test_sim_random SOURCES random_test.cpp LIBS nf::sim TEST_PREFIX sim.)
nf_add_gtest(test_sim_gyro SOURCES flicker_test.cpp gyro_model_test.cpp noise_theory_test.cpp LIBS nf::sim nf::dsp_northfinding
             TEST_PREFIX sim.)
nf_add_gtest(test_sim_instrument
  SOURCES attitude_test.cpp turntable_test.cpp inclinometer_test.cpp instrument_test.cpp
  LIBS nf::sim nf::dsp_northfinding TEST_PREFIX sim.)
nf_add_gtest(test_sim_presets SOURCES preset_test.cpp LIBS nf::sim TEST_PREFIX sim.)
nf_add_gtest(test_sim_encoder_signal SOURCES encoder_signal_test.cpp LIBS nf::sim nf::refmodel TEST_PREFIX sim.)
nf_add_gtest(test_sim_motor SOURCES motor_plant_test.cpp motor_drive_test.cpp LIBS nf::sim TEST_PREFIX sim.)
nf_add_gtest(test_sim_instrument_motor SOURCES instrument_motor_test.cpp LIBS nf::sim nf::dsp_northfinding
             TEST_PREFIX sim.)
nf_add_gtest(test_sim_fpga_model SOURCES fpga_model_test.cpp LIBS nf::sim nf::dsp_protocol TEST_PREFIX sim.)
nf_add_gtest(test_sim_plant_drive SOURCES plant_drive_test.cpp LIBS nf::sim TEST_PREFIX sim.)
nf_add_gtest(test_sim_host_session SOURCES host_session_test.cpp LIBS nf::sim TEST_PREFIX sim.)
nf_add_gtest(test_sim_firmware_run SOURCES firmware_run_test.cpp LIBS nf::sim nf::dsp_app TEST_PREFIX sim.)
