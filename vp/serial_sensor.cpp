#include "vp/serial_sensor.hpp"

#include <utility>

#include "vp/uart_wave.hpp"

namespace nf::vp {

SerialSensor::SerialSensor(sc_core::sc_module_name name, MessageSource source)
    : sc_module(name), source_(std::move(source)) {
  SC_THREAD(run);
}

void SerialSensor::run() {
  txd.write(true);
  for (;;) {
    // Absolute times, so the message rate does not drift with the SystemC time resolution.
    const double at = source_.next_start_s();
    const double now = sc_core::sc_time_stamp().to_seconds();
    if (at > now) sc_core::wait(sc_core::sc_time(at - now, sc_core::SC_SEC));
    const sim::Transmission tr = source_.take();
    if (!tr.sent || tr.bytes.empty()) {
      ++silent_;
      continue;
    }
    ++messages_;
    bytes_ += tr.bytes.size();
    send_uart_bytes(txd, tr.bytes.data(), tr.bytes.size(), tr.baud);
  }
}

MessageSource plant_source(sim::Plant& plant, sim::SensorPort port, std::function<void()> catch_up) {
  MessageSource s;
  s.next_start_s = [&plant, port] { return plant.next_start_s(port); };
  s.take = [&plant, port, catch_up = std::move(catch_up)] {
    catch_up();
    return plant.take(port);
  };
  return s;
}

}  // namespace nf::vp
