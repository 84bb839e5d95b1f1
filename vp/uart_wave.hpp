#pragma once
// A UART transmitter's waveform in SystemC time, for the device modules: 8N1 characters whose bit
// edges fall at exact real-valued times start + k / baud (as sim/uart_line.hpp defines the line),
// written only where the level changes, so a line costs one SystemC event per edge rather than one
// per FPGA clock (sim::UartLine's clock-by-clock next() would cost a call per clock and line).
// Call from an SC_THREAD: it waits until the last stop bit has ended.

#include <cstddef>
#include <cstdint>

#include <systemc>

namespace nf::vp {

void send_uart_bytes(sc_core::sc_out<bool>& line, const std::uint8_t* data, std::size_t n, double baud);

}  // namespace nf::vp
