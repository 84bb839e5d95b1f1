#pragma once
// The plant at model fidelity as a time-stepped model: everything outside the FPGA that the FPGA
// model (sim/fpga_model.hpp) connects to. A site on the rotating Earth; a base with a heading, a
// tilt, its disturbances (sway, jitter, a scripted bump); the FOG on the dial (one axis, g_y by
// default) with the gyro error model; its temperatures and status; the inclinometer, the compass
// and the GPS receiver on the base; the motor and dial driven by nf_pwm's gate patterns period by
// period; the encoder's sin/cos signals and index at any time.
//
// The models are SimulatedInstrument's (docs/simulation.md), reused, not copied: GyroModel,
// BaseMotion, Inclinometer, the compass reading, ThermalSpec; MotorPlant through run_bridge_period
// (sim/pwm_bridge.hpp); EncoderSignal; the frame and sentence encoders of sim/sensor_frames.hpp.
//
// Two clocks advance:
//   - the motor: pwm_period() integrates one PWM period from motor_time_s(); rest_until() lets
//     the dial rest (or coast with the gates off) until a time. The dial angle is recorded at every
//     step boundary while it moves (dial_at()).
//   - the sensors: each sensor port has a schedule of transmissions (next_start_s()); take() makes
//     the next one, its content computed then. The FOG frame of sample k covers [k dt, (k+1) dt)
//     and starts (k+1) dt + fog_latency_s; its truth needs the dial up to (k+1) dt, so take()
//     requires motor_time_s() >= its start (the FPGA model takes a transmission at its start time,
//     after moving the motor there). Samples are generated in order, so takes in start-time order.
// Fault injections are data (PlantFaults): each acts from its time on.
// Deterministic for a config (seed included) and a sequence of calls.

#include <cstdint>
#include <deque>
#include <memory>
#include <optional>
#include <vector>

#include "dsp/math/frames.hpp"
#include "refmodel/motor/pwm.hpp"
#include "sim/encoder_signal.hpp"
#include "sim/gyro_model.hpp"
#include "sim/instrument.hpp"
#include "sim/motor_drive.hpp"
#include "sim/motor_plant.hpp"
#include "sim/pwm_bridge.hpp"
#include "sim/unit_mounting.hpp"
#include "sim/sensor_frames.hpp"

namespace nf::sim {

// The "base disturbed" fault: the base knocked to another attitude at t_s, along a raised-cosine
// ramp of rise_s; with duration_s > 0 it returns (another ramp) duration_s after the first began
// (an impulse); with 0 it stays (a step).
struct BaseBump {
  double t_s = 0.0;
  double heading_rad = 0.0, pitch_rad = 0.0, roll_rad = 0.0;
  double rise_s = 0.05;
  double duration_s = 0.0;
};

struct PlantFaults {
  std::optional<double> gyro_frames_stop_s;  // the FOG sends nothing from t on
  std::optional<double> gyro_status_bad_s;   // the FOG's status byte is gyro_bad_status from t on
  std::uint8_t gyro_bad_status = 0x05;       // light source ok, loop not locked, self-test ok
  double fog_drop_probability = 0.0;         // each frame lost with this probability (its counter still counts)
  double fog_drop_from_s = 0.0;              // ... from this time on
  std::optional<double> inclinometer_silent_s;
  std::optional<double> encoder_open_s;  // the encoder's wires open from t on: the ADC reads mid-scale (0)
  EncoderBreak encoder_break = EncoderBreak::kBothOpen;  // which: the connector off, or the sin wire only
  std::optional<double> dial_jammed_s;                   // the dial jammed (held whatever the torque) from t on
  std::optional<double> dial_drag_s;                     // a dragging bearing from t on: extra viscous torque
  double dial_drag_nm_per_radps = 0.0;
  bool gps_never_fixes = false;
  std::optional<BaseBump> bump;
  bool encoder_no_index = false;  // the encoder's index mark never comes (a broken track or wire)
  // Counts lost: from encoder_glitch_s on, the first time the dial turns, the sin/cos signals
  // follow a phantom path that slips encoder_glitch_periods whole signal periods, one per
  // encoder_glitch_ramp_s_per_period (3277 counts per 50-us sample at 1 ms: with the dial's own
  // step at 480 deg/s still within the interpolator's quarter period, no overspeed flag), then the
  // true signals again: the count is off by that many periods and nothing but the index mark can
  // tell. A synthetic worst case of lost counts (real noise on the lines more often trips the
  // overspeed or amplitude flag), timed to the motor's being driven, when its noise couples in.
  std::optional<double> encoder_glitch_s;
  int encoder_glitch_periods = -1;
  double encoder_glitch_ramp_s_per_period = 1e-3;
};

struct PlantConfig {
  double latitude_rad = 0.0;
  double longitude_rad = 0.0;
  double altitude_m = 50.0;
  BaseSpec base;
  GyroSpec gyro;  // the FOG (a preset, or zeros for a perfect one)
  dsp::GyroAxis gyro_axis = dsp::GyroAxis::Y;
  InclinometerSpec inclinometer;
  CompassSpec compass;
  ThermalSpec thermal;
  MotorPlantSpec motor;
  EncoderSignalSpec encoder = MotorDriveSpec::default_encoder();  // index_dial_rad: the index offset
  FogMounting fog_mounting;            // the FOG's axis in this unit (the scale factor is gyro.scale_factor_ppm)
  double initial_dial_rad = 0.0;       // where the dial rests at power-on
  double gyro_on_s = kDefaultGyroOnS;  // how long the FOG has been on at t = 0 (its warm-up elapsed)
  // Timing of the sensors' transmissions.
  double fog_rate_hz = 1000.0;
  double fog_latency_s = 20e-6;          // frame start after its sample interval ends
  double fog_reference_c = 25.0;         // T1, T2 = reference + the thermal offset
  double fog_circuit_offset_c = 5.0;     // T_circuit - T1
  double inclinometer_latency_s = 2e-3;  // frame start after its reading (>= one FOG sample)
  double compass_rate_hz = 8.0;
  double compass_phase_s = 0.01;
  double gps_phase_s = 0.1;                // GGA then RMC each second, from this offset
  double gps_first_fix_s = 1.0;            // no fix before (time to first fix)
  double gps_utc_start_s = 12.0 * 3600.0;  // UTC time of day at t = 0
  GpsReceiverSpec gps_receiver;            // the sentences' format (default "nmea2")
  std::uint64_t seed = 1;
  PlantFaults faults;
};

// The unit's installation errors into a plant configuration: the index mark's dial angle, the
// FOG's axis, its scale factor (replacing the gyro spec's).
void apply_mounting(const UnitMounting& mounting, PlantConfig& config);

// A dial angle in [0, 2 pi) drawn from a run's seed (its own stream): where the dial rests at
// power-on when a scenario does not say.
double initial_dial_from_seed(std::uint64_t seed);

enum class SensorPort : int { kFog = 0, kInclinometer = 1, kCompass = 2, kGps = 3 };
inline constexpr int kSensorPorts = 4;

// One message on a sensor's line: bytes back to back, 8N1, from the start bit at start_s.
struct Transmission {
  double start_s = 0.0;
  double baud = 0.0;
  std::vector<std::uint8_t> bytes;
  bool sent = true;  // false: the sensor stayed silent (a dropped or stopped frame): nothing on the line
};

class Plant {
 public:
  explicit Plant(const PlantConfig& config);
  ~Plant();
  Plant(Plant&&) noexcept;
  Plant& operator=(Plant&&) noexcept;

  const PlantConfig& config() const;

  // ---- Motor and dial
  double motor_time_s() const;
  // One PWM period from motor_time_s() (2 top clocks): nf_pwm's pattern on the bridge and motor.
  BridgePeriod pwm_period(nf::ref::pwm::PwmPeriod& pwm, std::int16_t duty, std::uint16_t top, std::uint8_t deadtime,
                          std::uint32_t off_from, bool fault_latched, const BridgeTiming& timing);
  // The gates off until t_s (>= motor_time_s()): the dial rests, or coasts to rest if it moves.
  void rest_until(double t_s);
  // The gates as a platform watched them clock by clock over [motor_time_s(), until_s) (the
  // virtual platform's H-bridge, vp): the motor integrated under the window's average
  // bridge voltage. A window of no whole clock only moves the time.
  void drive(const BridgeWindow& window, double until_s);
  // No current, no motion: nothing changes until the gates switch again.
  bool motor_at_rest() const;
  bool over_current() const;  // the comparator's line is low
  // The motor state at the start of a period, to integrate it again with another turn-off.
  struct MotorSnapshot;
  std::shared_ptr<const MotorSnapshot> snapshot() const;
  void restore(const MotorSnapshot& s);

  // The true dial angle at t_s <= motor_time_s() (linear between the recorded steps). The record
  // keeps what the sensors still need: from the oldest gyro sample not yet made, and at least the
  // last millisecond; earlier times give the oldest kept angle.
  double dial_at(double t_s) const;
  double dial_rad() const;
  double dial_rate_radps() const;
  double current_a() const;  // the motor current at motor_time_s()

  // ---- Encoder: one ADC conversion at t_s <= motor_time_s() (noise, quantization, the open wire,
  // the glitch; conversions in time order).
  EncoderSample encoder_sample(double t_s);
  // The index mark at t_s <= motor_time_s() (none with encoder_no_index).
  bool encoder_index(double t_s) const;
  // When the glitch of PlantFaults began (nothing before it, or without one).
  std::optional<double> encoder_glitch_began_s() const;

  // ---- Sensors
  double next_start_s(SensorPort port) const;
  Transmission take(SensorPort port);

  // ---- Truth
  double true_heading_rad(double t_s) const;  // nominal plus the bump, [0, 2 pi)
  // The gyro samples generated so far and the last one's true rate (rad/s, before the error model).
  std::uint64_t fog_samples() const;
  // Times at which a fault injection changes something no transmission announces (the encoder
  // wire, the jam), in order: the FPGA model takes an encoder sample there.
  std::vector<double> fault_times() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace nf::sim
