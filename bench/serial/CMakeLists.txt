# Serial campaigns on the refmodels (which the RTL matches bit for bit): the receiver's rate
# tolerance and frames lost / false frames at a bit error rate (docs/protocols.md quotes both).
add_executable(uart_rate_sweep uart_rate_sweep.cpp)
target_link_libraries(uart_rate_sweep PRIVATE nf::refmodel nf::sim nf::options)
add_executable(serial_ber serial_ber.cpp)
target_link_libraries(serial_ber PRIVATE nf::refmodel nf::sim nf::options)
