#pragma once
// What the virtual platform's device modules ask of the plant, kept thin so the plant behind it
// can be switched (today sim_plant.hpp on the existing sim/ models; the shared sim/plant.hpp of the
// model fidelity when it lands). Times are seconds of simulated time since power-on.

#include <cstdint>
#include <string>
#include <vector>

#include "sim/encoder_signal.hpp"
#include "sim/motor_plant.hpp"
#include "sim/sensor_frames.hpp"

namespace nf::vp {

class PlantPort {
 public:
  virtual ~PlantPort() = default;

  // One FOG frame sent at t (its rate the mean over the frame interval before t).
  virtual sim::FogFrameValues fog(double t_s) = 0;
  virtual sim::InclinometerFrameValues inclinometer(double t_s) = 0;
  // The compass sentence's heading, roll and pitch (rad).
  struct CompassReading {
    double heading_rad = 0, roll_rad = 0, pitch_rad = 0;
  };
  virtual CompassReading compass(double t_s) = 0;
  struct GpsFix {
    double latitude_rad = 0, longitude_rad = 0;
    bool valid = true;
  };
  virtual GpsFix gps(double t_s) = 0;

  // One conversion of the encoder's dual ADC at t.
  virtual sim::EncoderSample encoder(double t_s) = 0;
  // The encoder's index mark now.
  virtual bool encoder_index() const = 0;

  // The H-bridge's gate pattern over [t - seconds, t) drives the motor; returns true when the
  // over-current comparator trips (|i| at or above the trip level) in that window.
  virtual bool drive(const sim::BridgeWindow& window, double seconds) = 0;
  virtual bool over_current() const = 0;

  // Truth, for the verdict.
  virtual double true_heading_rad() const = 0;
  virtual double true_dial_rad() const = 0;
};

}  // namespace nf::vp
