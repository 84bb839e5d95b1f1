#pragma once
// A sensor that sends on a serial line (FOG, inclinometer, compass, GPS): it waits until its
// source's next message is due, takes it (its content is computed then) and sends its bytes back
// to back, bit by bit, on txd at the message's rate. A message the sensor does not send (a dropped
// or stopped frame: fault injection) leaves the line idle.
//
// On the platform the source is the shared plant (sim/plant.hpp, the model fidelity's): its
// schedule and its transmissions, with the plant's motor brought to the present first (the FOG's
// truth needs the dial up to the frame's start).

#include <cstdint>
#include <functional>

#include <systemc>

#include "sim/plant.hpp"

namespace nf::vp {

struct MessageSource {
  std::function<double()> next_start_s;     // when the next message starts
  std::function<sim::Transmission()> take;  // called at that time
};

class SerialSensor : public sc_core::sc_module {
 public:
  sc_core::sc_out<bool> txd{"txd"};

  SerialSensor(sc_core::sc_module_name name, MessageSource source);
  SC_HAS_PROCESS(SerialSensor);

  std::uint64_t messages() const { return messages_; }  // sent
  std::uint64_t silent() const { return silent_; }      // taken but not sent
  std::uint64_t bytes() const { return bytes_; }

 private:
  void run();

  MessageSource source_;
  std::uint64_t messages_ = 0, silent_ = 0, bytes_ = 0;
};

// The plant's sensor `port` as a source; `catch_up` brings the plant's motor to the present.
MessageSource plant_source(sim::Plant& plant, sim::SensorPort port, std::function<void()> catch_up);

}  // namespace nf::vp
