# uart_tx: C simulation against the refmodel (CTest hls.csim.uart_tx, label hls).
nf_hls_csim(uart_tx SOURCES uart_tx.cpp uart_tx_test.cpp LIBS nf::tb nf::refmodel TIMEOUT 120)
target_include_directories(hls_csim_uart_tx PRIVATE ${PROJECT_SOURCE_DIR})
