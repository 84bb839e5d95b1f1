#pragma once
// A sensor that sends on a serial line (FOG, inclinometer, compass, GPS): every `period_s` from
// `first_s` on it asks its source for the bytes of that instant (a frame or sentences, from the
// plant through sim/sensor_frames.hpp) and sends them bit by bit on txd. A source may return no
// bytes (a silent sensor: fault injection).

#include <cstdint>
#include <functional>
#include <vector>

#include <systemc>

#include "testbench/vp/plant_port.hpp"

namespace nf::vp {

class SerialSensor : public sc_core::sc_module {
 public:
  using Source = std::function<std::vector<std::uint8_t>(double t_s)>;

  sc_core::sc_out<bool> txd{"txd"};

  SerialSensor(sc_core::sc_module_name name, double baud, double period_s, double first_s, Source source);
  SC_HAS_PROCESS(SerialSensor);

  std::uint64_t messages() const { return messages_; }
  std::uint64_t bytes() const { return bytes_; }

 private:
  void run();

  double baud_, period_s_, first_s_;
  Source source_;
  std::uint64_t messages_ = 0, bytes_ = 0;
};

// The project's default profiles (DESIGN.md "Serial protocols") on a plant.
struct SensorTiming {
  double baud, period_s, first_s;
};
inline constexpr SensorTiming kFogTiming{921600, 1e-3, 0.5e-3};
inline constexpr SensorTiming kInclinometerTiming{115200, 1.0 / 50, 3e-3};
inline constexpr SensorTiming kCompassTiming{19200, 1.0 / 8, 7e-3};
inline constexpr SensorTiming kGpsTiming{9600, 1.0, 11e-3};

SerialSensor::Source fog_source(PlantPort& plant);
SerialSensor::Source inclinometer_source(PlantPort& plant);
SerialSensor::Source compass_source(PlantPort& plant);
// GGA then RMC, once per fix; UTC starts at `utc0_s` seconds of day.
SerialSensor::Source gps_source(PlantPort& plant, double utc0_s = 12 * 3600.0);

}  // namespace nf::vp
