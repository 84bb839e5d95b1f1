nf_add_gtest(test_dsp_math SOURCES math/frames_test.cpp math/units_test.cpp LIBS nf::dsp_math)

# North-finding library: formulas, solver, plan, preprocessing, Allan deviation.
find_package(rapidcheck REQUIRED)
nf_add_gtest(test_dsp_northfinding
  SOURCES
    northfinding/paper_formulas_test.cpp
    northfinding/general_solver_known_answer_test.cpp
    northfinding/general_solver_sweep_test.cpp
    northfinding/general_solver_statistics_test.cpp
    northfinding/general_solver_refusal_test.cpp
    northfinding/plan_test.cpp
    northfinding/dwell_test.cpp
    northfinding/allan_test.cpp
    northfinding/installation_calibration_test.cpp
    northfinding/drift_noise_test.cpp
  LIBS nf::dsp_northfinding rapidcheck rapidcheck_gtest)
target_include_directories(test_dsp_northfinding PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(test_dsp_northfinding PRIVATE
  NF_SOLVER_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/northfinding/data")

# Serial protocols: frame and sentence decoders, output sentences, host commands (with sim's encoders).
nf_add_gtest(test_dsp_protocol
  SOURCES protocol/binary_frames_test.cpp protocol/sentences_test.cpp protocol/gps_corpus_test.cpp
  LIBS nf::dsp_protocol nf::sim)
# The GPS corpus: real receivers' formats, each line with what the decoder must give.
target_compile_definitions(test_dsp_protocol PRIVATE NF_GPS_CORPUS="${CMAKE_CURRENT_SOURCE_DIR}/protocol/data/gps_corpus.txt")
# gpsd 3.22 as the oracle of the corpus's latitudes (gpsfake; scripts/bootstrap installs it): label interop.
# gpsfake runs a gpsd of its own: one gpsfake at a time (RESOURCE_LOCK gpsfake, the interop tests'
# too), or two of them in parallel clash and fail.
nf_add_gtest(test_dsp_protocol_gpsd SOURCES protocol/gps_gpsd_interop_test.cpp LIBS nf::dsp_protocol LABELS interop
             TIMEOUT 300 RESOURCE_LOCK gpsfake)
target_compile_definitions(test_dsp_protocol_gpsd PRIVATE NF_GPS_CORPUS="${CMAKE_CURRENT_SOURCE_DIR}/protocol/data/gps_corpus.txt")

# Firmware control: encoder angle, encoder self-calibration (on the signal model and the refmodel),
# motion profile, position loop (on a small ideal plant of its own; the closed loop on the real plant
# model is in tests/sim/motor_drive_test.cpp).
nf_add_gtest(test_dsp_control SOURCES control/encoder_angle_test.cpp control/encoder_calibration_test.cpp
             control/motion_profile_test.cpp control/position_loop_test.cpp control/homing_test.cpp
             LIBS nf::dsp_control nf::sim nf::refmodel)

# The FPGA driver on a fake register file (tests/dsp/hal/fake_fpga: the map's semantics, scripted
# sensors, an ideal motor), and the board's MmioBus over an array.
add_library(nf_test_fake_fpga STATIC hal/fake_fpga.cpp)
target_include_directories(nf_test_fake_fpga PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(nf_test_fake_fpga PUBLIC nf::dsp_hal nf::dsp_control nf::dsp_northfinding nf::sim
                      PRIVATE nf::options)
nf_add_gtest(test_dsp_hal SOURCES hal/fpga_test.cpp LIBS nf::dsp_hal nf_test_fake_fpga nf::refmodel)

# The firmware (workflow, faults, recovery) end to end over the fake FPGA.
nf_add_gtest(test_dsp_app SOURCES app/firmware_test.cpp app/firmware_home_test.cpp app/firmware_calibration_test.cpp
             LIBS nf::dsp_app nf_test_fake_fpga)

# The generated register-map header (rtl/top/regmap.json -> dsp/hal/registers.hpp).
nf_add_gtest(test_dsp_hal_registers SOURCES hal/registers_test.cpp LIBS nf::regmap)
