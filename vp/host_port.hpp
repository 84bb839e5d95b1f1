#pragma once
// The host (display or PC) on the output port, 115200 8N1: it sends commands on the FPGA's
// host_rxd_i and decodes host_txd_o bit by bit (start-bit edge, samples at the bit centres, stop
// bit checked) into lines. Every complete line ($...*hh) goes to the callback. idle_since() tells
// whether the FPGA's transmitter has stopped: back to back, its next start bit follows a stop bit
// within a clock, so a line high for more than a bit after a stop bit's middle means its FIFO was
// empty.

#include <cstdint>
#include <deque>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <systemc>

namespace nf::vp {

class HostPort : public sc_core::sc_module {
 public:
  sc_core::sc_out<bool> rxd{"rxd"};  // to the FPGA's host_rxd_i
  sc_core::sc_in<bool> txd{"txd"};   // from the FPGA's host_txd_o

  explicit HostPort(sc_core::sc_module_name name, double baud = 115200);
  SC_HAS_PROCESS(HostPort);

  // Queues a whole sentence ("$PNSKCMD,SEEK,2POS*hh\r\n"): sent as soon as the line is free.
  void send(const std::string& sentence);
  void on_line(std::function<void(const std::string&)> f) { on_line_ = std::move(f); }

  const std::vector<std::string>& lines() const { return lines_; }
  // Between lines and between characters: when the last character's stop bit was sampled, or
  // nothing while a character or a line is still coming.
  std::optional<sc_core::sc_time> idle_since() const;
  double baud() const { return baud_; }
  std::uint64_t framing_errors() const { return framing_errors_; }

 private:
  void sender();
  void receiver();

  double baud_;
  std::deque<std::string> queue_;
  sc_core::sc_event queued_;
  std::string partial_;
  bool in_character_ = false;
  sc_core::sc_time last_stop_;
  std::vector<std::string> lines_;
  std::function<void(const std::string&)> on_line_;
  std::uint64_t framing_errors_ = 0;
};

}  // namespace nf::vp
