#include "vp/host_port.hpp"

#include "vp/uart_wave.hpp"

namespace nf::vp {

HostPort::HostPort(sc_core::sc_module_name name, double baud) : sc_module(name), baud_(baud) {
  SC_THREAD(sender);
  SC_THREAD(receiver);
}

void HostPort::send(const std::string& sentence) {
  queue_.push_back(sentence);
  queued_.notify(sc_core::SC_ZERO_TIME);
}

void HostPort::sender() {
  rxd.write(true);
  for (;;) {
    while (queue_.empty()) sc_core::wait(queued_);
    const std::string s = queue_.front();
    queue_.pop_front();
    send_uart_bytes(rxd, reinterpret_cast<const std::uint8_t*>(s.data()), s.size(), baud_);
  }
}

std::optional<sc_core::sc_time> HostPort::idle_since() const {
  if (in_character_ || !partial_.empty()) return std::nullopt;
  return last_stop_;
}

void HostPort::receiver() {
  const sc_core::sc_time bit(1.0 / baud_, sc_core::SC_SEC);
  for (;;) {
    if (txd.read()) sc_core::wait(txd.negedge_event());
    in_character_ = true;
    sc_core::wait(bit / 2);
    if (txd.read()) {  // a glitch, not a start bit
      in_character_ = false;
      continue;
    }
    unsigned byte = 0;
    for (int b = 0; b < 8; ++b) {
      sc_core::wait(bit);
      byte |= (txd.read() ? 1u : 0u) << b;
    }
    sc_core::wait(bit);
    in_character_ = false;
    last_stop_ = sc_core::sc_time_stamp();
    if (!txd.read()) {
      ++framing_errors_;
      continue;
    }
    const char c = static_cast<char>(byte);
    if (c == '\n') {
      if (!partial_.empty() && partial_.back() == '\r') partial_.pop_back();
      lines_.push_back(partial_);
      partial_.clear();
      if (on_line_) on_line_(lines_.back());
    } else {
      partial_ += c;
    }
  }
}

}  // namespace nf::vp
