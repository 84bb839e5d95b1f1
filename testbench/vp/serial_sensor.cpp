#include "testbench/vp/serial_sensor.hpp"

#include "testbench/vp/uart_wave.hpp"

namespace nf::vp {

SerialSensor::SerialSensor(sc_core::sc_module_name name, double baud, double period_s, double first_s, Source source)
    : sc_module(name), baud_(baud), period_s_(period_s), first_s_(first_s), source_(std::move(source)) {
  SC_THREAD(run);
}

void SerialSensor::run() {
  txd.write(true);
  for (std::uint64_t k = 0;; ++k) {
    // Absolute times, so the message rate does not drift with the SystemC time resolution.
    const double at = first_s_ + static_cast<double>(k) * period_s_;
    const double now = sc_core::sc_time_stamp().to_seconds();
    if (at > now) sc_core::wait(sc_core::sc_time(at - now, sc_core::SC_SEC));
    const std::vector<std::uint8_t> msg = source_(at);
    if (msg.empty()) continue;
    ++messages_;
    bytes_ += msg.size();
    send_uart_bytes(txd, msg.data(), msg.size(), baud_);
  }
}

namespace {
std::vector<std::uint8_t> bytes_of(const std::string& s) { return {s.begin(), s.end()}; }
}  // namespace

SerialSensor::Source fog_source(PlantPort& plant) {
  return [&plant](double t) {
    const auto f = sim::encode_fog_frame(plant.fog(t));
    return std::vector<std::uint8_t>(f.begin(), f.end());
  };
}

SerialSensor::Source inclinometer_source(PlantPort& plant) {
  return [&plant](double t) {
    const auto f = sim::encode_inclinometer_frame(plant.inclinometer(t));
    return std::vector<std::uint8_t>(f.begin(), f.end());
  };
}

SerialSensor::Source compass_source(PlantPort& plant) {
  return [&plant](double t) {
    const auto c = plant.compass(t);
    return bytes_of(sim::encode_compass_sentence(c.heading_rad, c.roll_rad, c.pitch_rad));
  };
}

SerialSensor::Source gps_source(PlantPort& plant, double utc0_s) {
  return [&plant, utc0_s](double t) {
    const auto g = plant.gps(t);
    const double utc = utc0_s + t;
    return bytes_of(sim::encode_gga(g.latitude_rad, g.longitude_rad, utc, g.valid ? 1 : 0) +
                    sim::encode_rmc(g.latitude_rad, g.longitude_rad, utc, g.valid));
  };
}

}  // namespace nf::vp
