# frame_engine: C simulation against the refmodel (CTest hls.csim.frame_engine, label hls). The
# kernel steps the frame_asm kernel's function (hls/frame_asm/frame_asm_step.hpp).
nf_hls_csim(frame_engine SOURCES frame_engine.cpp frame_engine_test.cpp LIBS nf::tb nf::refmodel nf::sim TIMEOUT 120)
target_include_directories(hls_csim_frame_engine PRIVATE ${PROJECT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/hls/frame_asm)
