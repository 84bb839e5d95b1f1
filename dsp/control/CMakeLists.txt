# Firmware control functions: encoder counts to dial angle, encoder signal self-calibration, the
# turn's motion profile and the position loop of the PWM period interrupt.
add_library(nf_dsp_control STATIC
  encoder_angle.cpp
  encoder_calibration.cpp
  homing.cpp
  motion_profile.cpp
  position_loop.cpp
)
add_library(nf::dsp_control ALIAS nf_dsp_control)
target_include_directories(nf_dsp_control PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(nf_dsp_control PRIVATE nf::options)
