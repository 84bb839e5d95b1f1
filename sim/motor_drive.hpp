#pragma once
// The turntable drive in closed loop, at PWM-period resolution: the firmware's position loop
// (dsp::PositionLoop) on the period interrupt, nf_pwm at period level (nf::ref::pwm::PwmPeriod: the
// exact gate pattern of each period as run lengths), the H-bridge, motor and dial (MotorPlant), and
// the dial encoder's sin/cos signals (EncoderSignal) through the encoder interpolator's refmodel
// (nf::ref::encoder::EncoderInterp), whose position count is what the firmware sees.
//
// One step() is one PWM period (50 us at 20 kHz), starting at its period start:
//   1. nf_pwm takes the duty written during the previous period (the shadow register); the
//      watchdog checks that a write came within cfg_watchdog periods;
//   2. the encoder ADC, triggered by period_start_o, samples the signals at the true dial angle;
//      the interpolator updates its position count and fault flags;
//   3. the firmware's interrupt runs (PositionLoop::update) on that count and the PWM flags; its
//      register writes land firmware_write_clock clocks into the period: the duty into the shadow
//      register, enable_i (a falling enable turns the gates off from that clock; a rising one is
//      taken from the next period start, a conservative simplification of at most one period),
//      fault clears (the PWM's only with the comparator's line high, as the RTL does);
//   4. the gate pattern of the period drives the plant (run_bridge_period, sim/pwm_bridge.hpp: the
//      plant half, shared with the FPGA model), averaged over the period, or over its parts before
//      and after a turn-off clock, an over-current inside the period turning the gates off.
// Everything is deterministic for a spec (the encoder's ADC noise comes from `seed`).

#include <cstdint>
#include <vector>

#include "dsp/control/position_loop.hpp"
#include "refmodel/encoder/encoder_interp.hpp"
#include "refmodel/motor/pwm.hpp"
#include "sim/encoder_signal.hpp"
#include "sim/motor_plant.hpp"
#include "sim/pwm_bridge.hpp"

namespace nf::sim {

struct MotorDriveSpec {
  MotorPlantSpec plant;
  EncoderSignalSpec encoder = default_encoder();
  std::uint16_t encoder_amp_min = 12000;  // nf_encoder_interp amplitude window (input LSB)
  std::uint16_t encoder_amp_max = 36000;
  dsp::PositionLoopSpec loop;     // the firmware; its pwm_top and deadtime_clocks program nf_pwm too
  std::uint8_t pwm_watchdog = 4;  // cfg_watchdog_i: periods
  double clock_hz = 100e6;
  std::uint32_t firmware_write_clock = 1000;  // the interrupt's writes land 10 us into the period
  int substeps = 10;                          // plant integration steps per period
  double initial_dial_rad = 0.0;
  std::uint64_t seed = 1;  // encoder ADC noise

  // A realistic encoder front end: small offsets, gain and quadrature errors, harmonics and noise,
  // not calibrated out (the interpolator's corrections left neutral).
  static EncoderSignalSpec default_encoder();
};

// A broken encoder signal.
enum class EncoderBreak : std::uint8_t {
  kNone = 0,
  kSinOpen,   // the sin channel's wire open: the ADC reads mid-scale (0)
  kBothOpen,  // the connector off: both channels read 0
};

// One record per PWM period, at its start.
struct DriveSample {
  double t_s = 0;
  double dial_rad = 0;    // truth
  double rate_radps = 0;  // truth
  double current_a = 0;
  double measured_rad = 0;  // the firmware's angle
  std::int16_t duty = 0;    // the firmware's write of this period
  bool gates_on = false;    // some gate on at some clock of this period
  dsp::LoopState state = dsp::LoopState::kReleased;
};

class MotorDrive {
 public:
  explicit MotorDrive(const MotorDriveSpec& spec);

  dsp::PositionLoop& loop() { return loop_; }
  const dsp::PositionLoop& loop() const { return loop_; }

  // One PWM period.
  void step();
  // Steps until the loop is holding (settled) or in a fault, at most max_s; returns the time
  // stepped.
  double run_until_settled(double max_s);
  // Steps for `seconds`.
  void run_for(double seconds);
  // One record per period from now on (nullptr: none).
  void set_trace(std::vector<DriveSample>* trace) { trace_ = trace; }

  // Fault injection.
  MotorPlant& plant() { return plant_; }
  void set_encoder_break(EncoderBreak b) { break_ = b; }
  void set_firmware_halted(bool halted) { halted_ = halted; }  // the interrupt stops writing

  // Truth and the FPGA's state.
  const MotorPlant& plant() const { return plant_; }
  double time_s() const { return time_; }
  double period_s() const { return period_s_; }
  bool pwm_fault_latched() const { return fault_latched_; }
  bool pwm_watchdog() const { return watchdog_; }
  // Time of the last clock at which any gate was on (negative: never), and of the first clock of
  // the over-current comparator's line low (negative: never).
  double last_gate_on_s() const { return last_gate_on_; }
  double trip_s() const { return trip_; }
  const MotorDriveSpec& spec() const { return spec_; }

 private:
  MotorDriveSpec spec_;
  MotorPlant plant_;
  EncoderSignal encoder_;
  nf::ref::encoder::EncoderInterp interp_;
  nf::ref::encoder::Config interp_cfg_;
  dsp::PositionLoop loop_;
  nf::ref::pwm::PwmPeriod pwm_;
  double period_s_;
  double time_ = 0;
  // nf_pwm registers at period level.
  std::int16_t pending_duty_ = 0;
  bool enable_ = false;
  bool fault_latched_ = false;
  bool watchdog_ = false;
  int wd_count_ = 0;
  bool encoder_clear_ = false;
  EncoderBreak break_ = EncoderBreak::kNone;
  bool halted_ = false;
  double last_gate_on_ = -1.0, trip_ = -1.0;
  std::vector<DriveSample>* trace_ = nullptr;
};

// One turn measured on the truth: the firmware's turn_to(target_rad), stepped until it settles
// (holds), faults or max_s passes; then held for hold_check_s more, watching the dial.
struct TurnMetrics {
  bool settled = false;
  dsp::MotorFault fault = dsp::MotorFault::kNone;
  double settle_s = 0;                 // command to settled (the firmware's decision)
  double elapsed_s = 0;                // stepped until settled or faulted
  double final_error_rad = 0;          // true dial - target when settled
  double measured_error_rad = 0;       // the firmware's angle - target when settled
  double max_hold_error_rad = 0;       // largest |true dial - target| from settling to hold_check_s after
  double overshoot_rad = 0;            // largest excursion past the target in the turn's direction
  double max_following_error_rad = 0;  // largest |firmware reference - true dial| until settled
  double peak_rate_radps = 0;
  double peak_current_a = 0;
  std::uint32_t hold_corrections = 0;
};
TurnMetrics measure_turn(MotorDrive& drive, double target_rad, double max_s, double hold_check_s);

}  // namespace nf::sim
