#include "vp/uart_wave.hpp"

namespace nf::vp {

void send_uart_bytes(sc_core::sc_out<bool>& line, const std::uint8_t* data, std::size_t n, double baud) {
  using sc_core::SC_SEC;
  using sc_core::sc_time;
  const double t0 = sc_core::sc_time_stamp().to_seconds();
  const double bit = 1.0 / baud;
  std::size_t k = 0;  // bit index since t0
  bool level = line.read();
  auto put = [&](bool b) {
    if (b != level) {
      const double at = t0 + static_cast<double>(k) * bit;
      const double now = sc_core::sc_time_stamp().to_seconds();
      if (at > now) sc_core::wait(sc_time(at - now, SC_SEC));
      line.write(b);
      level = b;
    }
    ++k;
  };
  for (std::size_t i = 0; i < n; ++i) {
    put(false);  // start
    for (int b = 0; b < 8; ++b) put(((data[i] >> b) & 1) != 0);
    put(true);  // stop
  }
  const double end = t0 + static_cast<double>(k) * bit;
  const double now = sc_core::sc_time_stamp().to_seconds();
  if (end > now) sc_core::wait(sc_time(end - now, SC_SEC));
}

}  // namespace nf::vp
