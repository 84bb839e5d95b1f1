#pragma once
// The simulated instrument at model fidelity: a base on the Earth with a heading and a tilt, a
// turntable with the gyro axes on it, an inclinometer and a compass on the base. The workflow
// drives it step by step (read the compass, turn, dwell) and it appends what the sensors report
// to a SampleLog, turn samples and dwell samples alike.

#include <array>
#include <cstdint>
#include <memory>
#include <optional>

#include "dsp/northfinding/sample_log.hpp"
#include "sim/gyro_model.hpp"
#include "sim/motor_drive.hpp"

namespace nf::sim {

struct BaseSpec {
  double heading_rad = 0.0;
  double pitch_rad = 0.0;
  double roll_rad = 0.0;
  // Small disturbances (wind, footsteps): a sway about each horizontal axis and a random jitter.
  double sway_amplitude_rad = 0.0;
  double sway_frequency_hz = 0.0;
  double jitter_rad = 0.0;  // 1-sigma of a first-order Gauss-Markov attitude jitter
  double jitter_tau_s = 1.0;
};

struct InclinometerSpec {
  double noise_rad = 0.0;  // 1-sigma per reading
  double bias_pitch_rad = 0.0;
  double bias_roll_rad = 0.0;
  double resolution_rad = 1e-5 * 3.14159265358979323846 / 180.0;  // 1e-5 deg (DESIGN.md protocol)
  double rate_hz = 50.0;
};

struct CompassSpec {
  double noise_rad = 0.5 * 3.14159265358979323846 / 180.0;  // 1-sigma per reading
  double bias_rad = 1.0 * 3.14159265358979323846 / 180.0;   // residual declination and deviation
};

struct TurntableSpec {
  double max_rate_radps = 60.0 * 3.14159265358979323846 / 180.0;
  double accel_radps2 = 120.0 * 3.14159265358979323846 / 180.0;
  // A turn stops `settle_amplitude_rad` past the target, then the dial rings down to it as a damped
  // oscillator released from rest: amplitude * exp(-t/tau) * (cos(2 pi f t) + sin(2 pi f t) / (2 pi f tau))
  // (sim/turntable.hpp).
  double settle_amplitude_rad = 0.01 * 3.14159265358979323846 / 180.0;
  double settle_tau_s = 0.3;
  double settle_frequency_hz = 5.0;
  double encoder_resolution_rad = 0.0;  // quantization of the measured dial angle (0: none)
};

struct ThermalSpec {
  double initial_offset_c = 0.0;  // sensor temperature minus reference at power-on
  double final_offset_c = 0.0;    // where it settles
  double tau_s = 600.0;           // warm-up time constant
};

struct InstrumentConfig {
  double latitude_rad = 0.0;
  BaseSpec base;
  std::array<std::optional<GyroSpec>, 3> gyro{};  // per axis_index(); the single-FOG design: Y only
  InclinometerSpec inclinometer;
  CompassSpec compass;
  TurntableSpec turntable;
  ThermalSpec thermal;
  double rate_hz = 1000.0;             // gyro output rate
  double gyro_on_s = kDefaultGyroOnS;  // how long the gyro has been on at t = 0 (its warm-up elapsed)
  std::uint64_t seed = 1;
  // When set, every turn is driven in closed loop by the motor drive (sim/motor_drive.hpp: the
  // firmware's position loop, nf_pwm, H-bridge, motor, dial, encoder) instead of following the
  // kinematic profile of `turntable` (whose rates and ring-down are then unused; its
  // encoder_resolution_rad still quantizes the logged dial). The drive's initial dial is 0 and its
  // encoder noise seed comes from `seed`. The gyro sees the dial's true motion during the turn; a
  // dwell holds the dial still (the passive hold: gates off, friction holds it).
  std::optional<MotorDriveSpec> motor;
};

// Preconditions (the app validates its input; debug builds assert them): rate_hz > 0, |latitude|
// <= 90 deg, |pitch|, |roll| < 90 deg, turntable rate and acceleration > 0, settle_tau_s > 0 when
// settle_amplitude_rad > 0, jitter_tau_s > 0 when jitter_rad > 0, thermal tau_s > 0, inclinometer
// rate_hz > 0, noise figures >= 0; a log passed in has columns of one length (absent axes empty).
// Deterministic: the same config (seed included) and the same calls give a bit-identical log.
// Models, sample timing and the truth of each column: docs/simulation.md and instrument.cpp.
class SimulatedInstrument {
 public:
  explicit SimulatedInstrument(const InstrumentConfig& config);
  ~SimulatedInstrument();
  SimulatedInstrument(SimulatedInstrument&&) noexcept;
  SimulatedInstrument& operator=(SimulatedInstrument&&) noexcept;

  // One compass reading of the base heading (the coarse heading), rad in [0, 2*pi).
  double read_compass_rad();

  // Turns the dial to the absolute angle `target_dial_rad` (the direction is the sign of the
  // difference: no wrap, as a cabled turntable must), appending the samples of the turn and of
  // the ring-down to `log`. Time advances. With a motor drive: the samples until the position loop
  // settles (or faults: then until the dial has coasted to rest), at most 10 s.
  void turn_to(double target_dial_rad, dsp::SampleLog& log);

  // Rests for `dwell_s` seconds, appending the samples to `log`. Time advances.
  void dwell(double dwell_s, dsp::SampleLog& log);

  double time_s() const;
  double true_dial_rad() const;
  double true_heading_rad() const;
  // The base's actual tilt now (nominal plus disturbances), what a perfect inclinometer would read.
  double true_pitch_rad() const;
  double true_roll_rad() const;
  const InstrumentConfig& config() const;
  // The motor drive of a motor-driven instrument (its loop's status tells whether the last turn
  // settled or which fault it ended in); nullptr without one.
  const MotorDrive* motor_drive() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace nf::sim
