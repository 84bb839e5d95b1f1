# Plant and sensor models (nf::sim): Earth rate, FOG error model, base, turntable, inclinometer,
# compass, and the simulated instrument at model fidelity. No file I/O.

# Boost.Random (header-only): the engine and the ziggurat normal generator of sim/random.hpp.
find_package(Boost 1.74 REQUIRED)

# The FPGA model is sim/fpga_model.cpp and one sim/fpga_model_<part>.cpp per part of the top.
file(GLOB fpga_model_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/fpga_model*.cpp)
add_library(nf_sim STATIC
  base_motion.cpp
  encoder_signal.cpp
  flicker.cpp
  ${fpga_model_sources}
  gyro_model.cpp
  gyro_presets.cpp
  host_session.cpp
  inclinometer.cpp
  instrument.cpp
  motor_drive.cpp
  motor_plant.cpp
  noise_theory.cpp
  plant.cpp
  pwm_bridge.cpp
  sensor_frames.cpp
  slow_drift.cpp
  turntable.cpp
  unit_mounting.cpp
  uart_line.cpp
)
add_library(nf::sim ALIAS nf_sim)
target_include_directories(nf_sim PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(nf_sim PUBLIC nf::dsp_math nf::dsp_control nf::dsp_protocol nf::refmodel nf::regmap Boost::headers
                      PRIVATE nf::options fmt::fmt)
