#pragma once
// The virtual platform's plant on the existing sim/ models, until the shared sim/plant.hpp of the
// model fidelity lands: a still base on the Earth (heading, pitch, roll, latitude), the FOG's
// error model (sim/gyro_model) on the gyro's y axis at the dial angle, the inclinometer and a
// compass on the base, a GPS fix at the site, the dial's motor (sim/motor_plant) and encoder
// signals (sim/encoder_signal, the motor drive's default front end).

#include <cstdint>
#include <memory>
#include <string>

#include "testbench/vp/plant_port.hpp"

namespace nf::vp {

struct SimPlantConfig {
  double latitude_rad = 0.0;
  double longitude_rad = 0.0;
  double heading_rad = 0.0;
  double pitch_rad = 0.0;
  double roll_rad = 0.0;
  std::string gyro = "f120h-m";  // a sim/gyro_presets name
  double initial_dial_rad = 0.0;
  std::uint64_t seed = 1;
};

class SimPlant final : public PlantPort {
 public:
  explicit SimPlant(const SimPlantConfig& config);
  ~SimPlant() override;

  sim::FogFrameValues fog(double t_s) override;
  sim::InclinometerFrameValues inclinometer(double t_s) override;
  CompassReading compass(double t_s) override;
  GpsFix gps(double t_s) override;
  sim::EncoderSample encoder(double t_s) override;
  bool encoder_index() const override;
  bool drive(const sim::BridgeWindow& window, double seconds) override;
  bool over_current() const override;
  double true_heading_rad() const override { return config_.heading_rad; }
  double true_dial_rad() const override;

 private:
  struct Impl;
  SimPlantConfig config_;
  std::unique_ptr<Impl> impl_;
};

}  // namespace nf::vp
