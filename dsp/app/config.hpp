#pragma once
// What the firmware is configured with: dwell, limits of the fault checks, the position loop, the
// encoder scale and the FPGA settings. Defaults are the instrument's (DESIGN.md, docs/motor.md,
// docs/encoder.md): 60 s dwells, the 2048-line encoder with 2^16 counts per line (134217728
// counts per dial turn, rising counter-clockwise), the single FOG's rate as the rate about g_y.

#include <cstdint>
#include <optional>
#include <string>

#include "dsp/control/encoder_angle.hpp"
#include "dsp/control/homing.hpp"
#include "dsp/control/position_loop.hpp"
#include "dsp/hal/fpga.hpp"
#include "dsp/math/frames.hpp"
#include "dsp/math/units.hpp"
#include "dsp/northfinding/drift_noise.hpp"
#include "dsp/northfinding/installation_calibration.hpp"
#include "dsp/northfinding/plan.hpp"
#include "dsp/protocol/output_sentence.hpp"

namespace nf::dsp::app {

struct Limits {
  // Built-in test.
  double bit_timeout_s = 3.0;  // the sensor checks must pass within this
  int bit_gyro_frames = 100;   // healthy FOG frames wanted
  int bit_inclinometer_frames = 5;
  double bit_turn_rad = deg_to_rad(5.0);  // the motor check: out by this and back

  // Sensors alive (checked while a seek runs and when one starts).
  double gyro_timeout_s = 0.05;         // 50 frames at 1000 /s
  double inclinometer_timeout_s = 0.5;  // 25 frames at 50 /s
  double gyro_rate_hz = 1000.0;         // nominal FOG frame rate (expected frames per dwell)
  double frame_loss_limit = 0.01;       // lost / expected FOG frames of a dwell

  // Position.
  double position_wait_s = 5.0;  // a SEEK without a position waits this long for one

  // Coarse step (two-position mode).
  double coarse_s = 1.0;  // compass readings averaged (8 /s)
  int coarse_min_readings = 3;
  double compass_timeout_s = 3.0;        // not enough readings this long after the coarse step began
  double compass_declination_rad = 0.0;  // added to the compass heading

  // Tilt and disturbance.
  double max_tilt_rad = deg_to_rad(15.0);              // the compensable range (the solver's limit)
  double disturbance_tilt_rad = deg_to_rad(0.02);      // inclinometer change within a dwell, and between positions
  double disturbance_rate_radps = dph_to_radps(30.0);  // 0.1 s mean gyro rate change within a dwell
  double dial_tolerance_rad = deg_to_rad(0.002);       // dial movement within a dwell (the dwell rule)

  // Turns.
  double settle_s = 2.0;         // discarded after a turn settles, before the dwell records
  double turn_timeout_s = 10.0;  // command to settled, whatever the loop says

  // FPGA watchdog (ms without a kick; 0 off). The firmware kicks at every poll, at least every
  // max_sleep_s.
  std::uint16_t fpga_watchdog_ms = 500;
  double max_sleep_s = 0.1;
};

struct FirmwareConfig {
  double dwell_s = 60.0;         // default dwell per position (a SEEK may give its own)
  double report_period_s = 1.0;  // $PNSKPRG at least this often
  // Talker of the heading sentence ($HEHDT): the default; the host's $PNSKCMD,TALKER changes it.
  std::string heading_talker{protocol::kDefaultHeadingTalker};
  Limits limits;

  PositionLoopSpec loop;
  EncoderAngleSpec encoder;  // lines_per_rev 2048, direction +1 (docs/encoder.md, sim/motor_drive)
  // The home to the index mark at power-on (and again after the encoder lost its count); off, the
  // dial is counted from wherever it rested at power-on (only for the test that shows why not).
  bool home_to_index = true;
  HomingSpec homing;
  // This unit's installation calibration, as loaded at start-up (docs/calibration.md); a $PNSKCAL
  // host command replaces it.
  InstallationCalibration calibration;
  hal::EncoderConfig encoder_fpga;
  std::uint8_t pwm_watchdog_periods = 4;

  // The FOG frame's rate is the rate about this gyro axis, times fog_sign (DESIGN.md: the single
  // FOG's sensitive axis is g_y).
  GyroAxis fog_axis = GyroAxis::Y;
  double fog_sign = 1.0;

  // The FOG's flicker and rate random walk (its data sheet's Allan figures): the reported 1-sigma
  // counts what they correlate across the dwells (docs/solver.md); none: white noise only.
  std::optional<DriftNoise> gyro_drift;

  FirstPositionRule first_position = FirstPositionRule::Paper;
  double outlier_k = 5.0;  // the dwell's robust mean
  // At most this many samples per dwell are kept: frames are averaged in blocks beyond it (a 60 s
  // dwell keeps every frame; a 3600 s one averages 55).
  std::size_t max_dwell_samples = 65536;
};

}  // namespace nf::dsp::app
