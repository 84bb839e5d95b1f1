# frame_asm: C simulation against the refmodel (CTest hls.csim.frame_asm, label hls).
nf_hls_csim(frame_asm SOURCES frame_asm.cpp frame_asm_test.cpp LIBS nf::tb nf::refmodel nf::sim TIMEOUT 120)
target_include_directories(hls_csim_frame_asm PRIVATE ${PROJECT_SOURCE_DIR})
