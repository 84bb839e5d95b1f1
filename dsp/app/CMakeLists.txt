# The firmware application: the workflow state machine and the Firmware that runs it over the HAL.
add_library(nf_dsp_app STATIC names.cpp workflow.cpp firmware.cpp)
add_library(nf::dsp_app ALIAS nf_dsp_app)
target_link_libraries(nf_dsp_app PUBLIC nf::dsp_hal nf::dsp_control nf::dsp_northfinding nf::dsp_protocol
                      PRIVATE nf::options)

# The board's main program (board_main.cpp), compiled on the host only: it must build against the
# same firmware; it never runs here (the EMIF window is the DSP's).
add_library(nf_dsp_board_main OBJECT board_main.cpp)
target_link_libraries(nf_dsp_board_main PRIVATE nf::dsp_app nf::options)
