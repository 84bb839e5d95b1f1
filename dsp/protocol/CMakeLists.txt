# Firmware side of the serial ports: sensor frame and sentence decoders, output sentences, host
# commands. Byte layouts and checksums come from refmodel/serial (the one definition).
add_library(nf_dsp_protocol STATIC
  binary_frame.cpp
  compass_sentence.cpp
  fog_frame.cpp
  gps_sentence.cpp
  host_command.cpp
  inclinometer_frame.cpp
  nmea.cpp
  output_sentence.cpp
  text.cpp)
add_library(nf::dsp_protocol ALIAS nf_dsp_protocol)
target_link_libraries(nf_dsp_protocol PUBLIC nf::dsp_math PRIVATE nf::options)
