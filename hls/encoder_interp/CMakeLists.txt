# encoder_interp: C simulation against the refmodel (CTest hls.csim.encoder_interp, label hls).
nf_hls_csim(encoder_interp SOURCES encoder_interp.cpp encoder_interp_test.cpp LIBS nf::refmodel TIMEOUT 120)
target_include_directories(hls_csim_encoder_interp PRIVATE ${PROJECT_SOURCE_DIR})
