# uart_rx: C simulation against the refmodel (CTest hls.csim.uart_rx, label hls).
nf_hls_csim(uart_rx SOURCES uart_rx.cpp uart_rx_test.cpp LIBS nf::tb nf::refmodel nf::sim TIMEOUT 120)
target_include_directories(hls_csim_uart_rx PRIVATE ${PROJECT_SOURCE_DIR})
