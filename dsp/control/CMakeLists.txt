# Firmware control functions: encoder counts to dial angle, encoder signal self-calibration.
add_library(nf_dsp_control STATIC
  encoder_angle.cpp
  encoder_calibration.cpp
)
add_library(nf::dsp_control ALIAS nf_dsp_control)
target_include_directories(nf_dsp_control PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(nf_dsp_control PRIVATE nf::options)
