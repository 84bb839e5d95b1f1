# fifo: C simulation against the refmodel (CTest hls.csim.fifo, label hls).
nf_hls_csim(fifo SOURCES fifo.cpp fifo_test.cpp LIBS nf::tb nf::refmodel TIMEOUT 120)
target_include_directories(hls_csim_fifo PRIVATE ${PROJECT_SOURCE_DIR})
