// Encoder self-calibration, GIVEN a signal model with 5 % offsets, 5 % gain mismatch and 3 deg
// quadrature error (sim::EncoderSignal) through the bit-accurate interpolator (the FPGA at model
// fidelity), WHEN the DSP runs calibrate() on the extremes of one turn, THEN the interpolation
// error of the next turn falls from hundreds of LSB to what noise and quantization leave. The
// figures (before/after, LSB of 2^16 per period and dial arcsec) are printed and recorded.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <iostream>

#include "dsp/control/encoder_calibration.hpp"
#include "refmodel/encoder/encoder_interp.hpp"
#include "sim/encoder_signal.hpp"

namespace nf::dsp {
namespace {

namespace ref = nf::ref;

constexpr double kPi = 3.14159265358979323846;
constexpr double kArcsecPerLsb = 360.0 * 3600.0 / (2048.0 * 65536.0);

struct TurnResult {
  EncoderExtremes extremes;
  double worst_lsb = 0;
  double rms_lsb = 0;
};

ref::encoder::Config to_config(const EncoderCorrection& c) {
  ref::encoder::Config cfg;
  cfg.sin_offset = c.sin_offset;
  cfg.cos_offset = c.cos_offset;
  cfg.sin_gain = c.sin_gain;
  cfg.cos_gain = c.cos_gain;
  cfg.quad = c.quad;
  return cfg;
}

// One dial revolution at constant speed (about 37 samples per signal period), the statistics
// cleared at its start; the phase error against the true electrical angle of every sample.
TurnResult turn(sim::EncoderSignal& signal, const EncoderCorrection& correction, double start_rad) {
  ref::encoder::EncoderInterp fpga;
  const int n = 2048 * 37 + 11;
  TurnResult r;
  double sum2 = 0;
  for (int k = 0; k < n; ++k) {
    const double dial = start_rad + 2 * kPi * k / n;
    const sim::EncoderSample s = signal.sample(dial);
    ref::encoder::Input in;
    in.valid = true;
    in.sample = {s.sin, s.cos, s.index};
    in.cfg = to_config(correction);
    in.stat_clear = (k == 0);
    const ref::encoder::Result out = fpga.step(in);
    const double err = std::remainder(out.out.phase - signal.ideal_counts(dial), 65536.0);
    r.worst_lsb = std::max(r.worst_lsb, std::fabs(err));
    sum2 += err * err;
    const auto& st = out.stats;
    r.extremes = EncoderExtremes{st.sin.min, st.sin.max, st.cos.min,  st.cos.max,
                                 st.sum.min, st.sum.max, st.diff.min, st.diff.max};
  }
  r.rms_lsb = std::sqrt(sum2 / n);
  return r;
}

sim::EncoderSignalSpec erroneous_encoder() {
  sim::EncoderSignalSpec spec;
  spec.amplitude_lsb = 22000;
  spec.sin_offset_lsb = 0.05 * 22000;  // 5 % offsets
  spec.cos_offset_lsb = -0.05 * 22000;
  spec.gain_mismatch = 0.05;              // 5 % gain mismatch
  spec.quadrature_rad = 3.0 * kPi / 180;  // 3 deg quadrature error
  spec.noise_lsb = 2.0;
  return spec;
}

TEST(EncoderCalibration, OneTurnRemovesOffsetGainAndQuadratureErrors) {
  sim::EncoderSignal signal(erroneous_encoder(), 2026);
  const EncoderCorrection neutral;
  const TurnResult before = turn(signal, neutral, 0.1);
  const auto cal = calibrate(before.extremes, neutral);
  ASSERT_TRUE(cal) << cal.error().message;
  // What it found, against the truth of the model.
  EXPECT_NEAR(cal->sin_offset_lsb, 1100, 4);
  EXPECT_NEAR(cal->cos_offset_lsb, -1100, 4);
  EXPECT_NEAR(cal->cos_amplitude_lsb / cal->sin_amplitude_lsb, 1.05, 5e-4);
  EXPECT_NEAR(cal->quadrature_rad * 180 / kPi, 3.0, 0.05);
  const TurnResult after = turn(signal, cal->correction, 0.1);
  // A second pass, from the extremes taken with the first correction programmed.
  const auto cal2 = calibrate(after.extremes, cal->correction);
  ASSERT_TRUE(cal2) << cal2.error().message;
  const TurnResult after2 = turn(signal, cal2->correction, 0.1);

  std::cout << "interpolation error (LSB of 2^16 per period; dial arcsec):\n"
            << "  before calibration: worst " << before.worst_lsb << " (" << before.worst_lsb * kArcsecPerLsb
            << "\"), rms " << before.rms_lsb << " (" << before.rms_lsb * kArcsecPerLsb << "\")\n"
            << "  after one turn:     worst " << after.worst_lsb << " (" << after.worst_lsb * kArcsecPerLsb
            << "\"), rms " << after.rms_lsb << " (" << after.rms_lsb * kArcsecPerLsb << "\")\n"
            << "  after two turns:    worst " << after2.worst_lsb << " (" << after2.worst_lsb * kArcsecPerLsb
            << "\"), rms " << after2.rms_lsb << " (" << after2.rms_lsb * kArcsecPerLsb << "\")\n"
            << "  registers: offsets " << cal2->correction.sin_offset << "/" << cal2->correction.cos_offset << " gains "
            << cal2->correction.sin_gain << "/" << cal2->correction.cos_gain << " quad " << cal2->correction.quad
            << "\n";
  RecordProperty("before_worst_lsb", std::to_string(before.worst_lsb));
  RecordProperty("after_worst_lsb", std::to_string(after.worst_lsb));
  RecordProperty("after2_worst_lsb", std::to_string(after2.worst_lsb));

  EXPECT_GT(before.worst_lsb, 500);  // the uncorrected errors: about 0.1 rad electrical
  EXPECT_LT(after.worst_lsb, 15);    // noise (2 LSB on 22000: ~6 LSB peak) and the CORDIC
  EXPECT_LT(after2.worst_lsb, 15);
  EXPECT_LT(after.rms_lsb, 0.02 * before.rms_lsb);
}

TEST(EncoderCalibration, TargetAmplitudeIsWhatTheCorrectedChannelsGet) {
  sim::EncoderSignal signal(erroneous_encoder(), 7);
  const TurnResult before = turn(signal, EncoderCorrection{}, 0.0);
  EncoderCalibrationOptions opt;
  opt.target_amplitude_lsb = 30000;
  const auto cal = calibrate(before.extremes, EncoderCorrection{}, opt);
  ASSERT_TRUE(cal);
  const TurnResult after = turn(signal, cal->correction, 0.0);
  const double b = 0.5 * (after.extremes.sin_max - after.extremes.sin_min);
  EXPECT_NEAR(b, 30000, 30);  // the sin channel; cos reaches T after the quadrature step
}

TEST(EncoderCalibration, RefusesExtremesOfADialThatDidNotTurn) {
  EncoderExtremes still{100, 140, 21990, 22010, 22100, 22140, -21900, -21860};
  const auto cal = calibrate(still, EncoderCorrection{});
  ASSERT_FALSE(cal);
  EXPECT_EQ(cal.error().field, "extremes");
  EncoderCorrection zero_gain;
  zero_gain.sin_gain = 0;
  EXPECT_FALSE(calibrate(EncoderExtremes{-20000, 20000, -20000, 20000, -28000, 28000, -28000, 28000}, zero_gain));
}

}  // namespace
}  // namespace nf::dsp
