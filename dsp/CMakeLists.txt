# Firmware (nf::dsp). Nothing here includes sim/: the firmware never knows what it runs on.

# Vocabulary types and the math of frames and Earth rate: header-only.
add_library(nf_dsp_math INTERFACE)
add_library(nf::dsp_math ALIAS nf_dsp_math)
target_include_directories(nf_dsp_math INTERFACE ${PROJECT_SOURCE_DIR})
target_link_libraries(nf_dsp_math INTERFACE Eigen3::Eigen)

add_subdirectory(northfinding)
add_subdirectory(protocol)
add_subdirectory(control)
add_subdirectory(hal)
add_subdirectory(app)
