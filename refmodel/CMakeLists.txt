# Bit-accurate reference models of the FPGA blocks (nf::ref): the specification the RTL and the
# HLS kernels must match bit for bit. C++ standard library only.
# Every block folder's sources (a new block's folder needs nothing here).
file(GLOB nf_refmodel_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*/*.cpp)
add_library(nf_refmodel STATIC ${nf_refmodel_sources})
add_library(nf::refmodel ALIAS nf_refmodel)
target_include_directories(nf_refmodel PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(nf_refmodel PRIVATE nf::options)
