// The installation calibration's estimate (dsp/northfinding/installation_calibration.hpp): exact on
// noise-free runs whatever the offset, the same whatever calibration the runs applied, honest
// sigmas on noisy runs, and refusals with the field.

#include "dsp/northfinding/installation_calibration.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "dsp/math/units.hpp"
#include "dsp/northfinding/general_solver.hpp"

namespace nf::dsp {
namespace {

struct Truth {
  double offset_rad = deg_to_rad(41.7) + arcsec_to_rad(95.0);
  double scale_ppm = 60.0;
};

// Runs at the reference headings, four dial angles each (raw: counted from the index mark), on the
// paper's tilt; the rates as a FOG with the truth's errors reads them, then taken into the frame of
// `applied` as the firmware would report them.
std::vector<CalibrationRun> runs(const Truth& t, const std::vector<double>& headings_deg, double noise_radps,
                                 std::mt19937_64& rng, const InstallationCalibration& applied = {}) {
  std::normal_distribution<double> n(0.0, 1.0);
  std::vector<CalibrationRun> v;
  for (std::size_t r = 0; r < headings_deg.size(); ++r) {
    CalibrationRun run;
    run.reference_heading_rad = deg_to_rad(headings_deg[r]);
    run.latitude_rad = deg_to_rad(39.1);
    run.applied = applied;
    const double bias = dph_to_radps(0.05 + 0.01 * static_cast<double>(r));
    for (double dial_deg : {10.0, 100.0, 190.0, 280.0}) {
      PositionMeasurement p;
      const double raw = deg_to_rad(dial_deg);
      p.pitch_rad = deg_to_rad(4.0);
      p.roll_rad = deg_to_rad(-3.0);
      p.duration_s = 300;
      const double reading =
          (1.0 + t.scale_ppm * 1e-6) * model_rate(GyroAxis::Y, run.reference_heading_rad, run.latitude_rad,
                                                  raw + t.offset_rad, p.pitch_rad, p.roll_rad) +
          bias + noise_radps * n(rng);
      p.dial_rad = raw + applied.index_offset_rad;
      p.rate_radps[1] = corrected_rate(applied, reading);
      p.sigma_radps[1] = corrected_rate(applied, noise_radps > 0 ? noise_radps : dph_to_radps(0.003));
      run.positions.push_back(p);
    }
    v.push_back(run);
  }
  return v;
}

TEST(InstallationCalibration, NoiseFreeRunsGiveTheMountingExactlyWhateverTheOffset) {
  std::mt19937_64 rng(1);
  for (double offset_deg : {0.0, 41.7, 179.0, 250.5, 359.9}) {
    Truth t;
    t.offset_rad = deg_to_rad(offset_deg);
    const Expected<CalibrationEstimate> e = estimate_installation_calibration(runs(t, {0, 90, 180, 270}, 0.0, rng));
    ASSERT_TRUE(e) << e.error().field << ": " << e.error().message;
    EXPECT_NEAR(wrap_pi(e->calibration.index_offset_rad - t.offset_rad), 0.0, 1e-9) << offset_deg;
    EXPECT_NEAR(e->calibration.scale_factor_ppm, t.scale_ppm, 1e-3) << offset_deg;
    EXPECT_EQ(e->runs, 4);
    EXPECT_EQ(e->positions, 16);
    EXPECT_EQ(e->dof, 10);
    ASSERT_EQ(e->bias_radps.size(), 4u);
    EXPECT_NEAR(e->bias_radps[2], dph_to_radps(0.07), 1e-12);
  }
}

TEST(InstallationCalibration, TheCalibrationTheRunsAppliedIsTakenOut) {
  std::mt19937_64 rng(2);
  InstallationCalibration applied;
  applied.index_offset_rad = deg_to_rad(40.0);
  applied.scale_factor_ppm = -300.0;
  const Truth t;
  const Expected<CalibrationEstimate> e =
      estimate_installation_calibration(runs(t, {30, 120, 210, 300}, 0.0, rng, applied));
  ASSERT_TRUE(e);
  EXPECT_NEAR(wrap_pi(e->calibration.index_offset_rad - t.offset_rad), 0.0, 1e-9);
  EXPECT_NEAR(e->calibration.scale_factor_ppm, t.scale_ppm, 1e-3);
}

// 400 noisy calibrations: the errors over their reported sigmas have an RMS near 1: the chi-square
// window of 400 draws at 5 sigma above; wider below, since the sigmas are scaled up by
// sqrt(chi2/dof) whenever that exceeds 1 (with 10 degrees of freedom the RMS is then about 0.92).
TEST(InstallationCalibration, SigmasAreHonestOnNoisyRuns) {
  std::mt19937_64 rng(3);
  const Truth t;
  const double noise = dph_to_radps(0.003);
  double z2_offset = 0, z2_scale = 0;
  constexpr int kTrials = 400;
  for (int i = 0; i < kTrials; ++i) {
    const Expected<CalibrationEstimate> e = estimate_installation_calibration(runs(t, {0, 90, 180, 270}, noise, rng));
    ASSERT_TRUE(e);
    const double zo = wrap_pi(e->calibration.index_offset_rad - t.offset_rad) / e->sigma_index_offset_rad;
    const double zs = (e->calibration.scale_factor_ppm - t.scale_ppm) / e->sigma_scale_factor_ppm;
    z2_offset += zo * zo;
    z2_scale += zs * zs;
  }
  const double rms_o = std::sqrt(z2_offset / kTrials), rms_s = std::sqrt(z2_scale / kTrials);
  EXPECT_GT(rms_o, 0.75);
  EXPECT_LT(rms_o, 1.18);
  EXPECT_GT(rms_s, 0.75);
  EXPECT_LT(rms_s, 1.18);
}

// Two positions per run (the paper's mode), at headings that differ: the joint fit tells the offset
// from its mirror, which one two-position run alone cannot.
TEST(InstallationCalibration, TwoPositionRunsAtSeveralHeadingsSuffice) {
  std::mt19937_64 rng(5);
  const Truth t;
  auto two = runs(t, {20, 110, 200, 290}, 0.0, rng);
  for (CalibrationRun& r : two) r.positions = {r.positions[0], r.positions[2]};  // dials 10 and 190
  const Expected<CalibrationEstimate> e = estimate_installation_calibration(two);
  ASSERT_TRUE(e) << e.error().message;
  EXPECT_NEAR(wrap_pi(e->calibration.index_offset_rad - t.offset_rad), 0.0, 1e-9);
  EXPECT_NEAR(e->calibration.scale_factor_ppm, t.scale_ppm, 1e-3);
  EXPECT_EQ(e->dof, 2);
}

TEST(InstallationCalibration, RefusesWhatCannotGiveAnEstimate) {
  std::mt19937_64 rng(4);
  const Truth t;
  auto one = runs(t, {0}, 0.0, rng);
  EXPECT_EQ(estimate_installation_calibration(one).error().field, "runs");
  auto no_sigma = runs(t, {0, 90}, 0.0, rng);
  no_sigma[1].positions[2].sigma_radps[1].reset();
  EXPECT_EQ(estimate_installation_calibration(no_sigma).error().field, "runs[1].positions[2]");
  auto empty = runs(t, {0, 90}, 0.0, rng);
  empty[0].positions.clear();
  EXPECT_EQ(estimate_installation_calibration(empty).error().field, "runs[0].positions");
  auto few = runs(t, {0, 90}, 0.0, rng);
  few[0].positions.resize(1);
  few[1].positions.resize(2);  // 3 positions for 4 parameters
  EXPECT_EQ(estimate_installation_calibration(few).error().field, "positions");
  auto nan = runs(t, {0, 90}, 0.0, rng);
  nan[0].positions[0].rate_radps[1] = std::nan("");
  EXPECT_EQ(estimate_installation_calibration(nan).error().field, "runs[0].positions[0]");
  // Every position at one dial angle: the scale factor and the biases cannot be told apart.
  auto one_dial = runs(t, {0, 90, 180}, 0.0, rng);
  for (CalibrationRun& r : one_dial)
    for (PositionMeasurement& p : r.positions) p.dial_rad = 0.3;
  EXPECT_EQ(estimate_installation_calibration(one_dial).error().field, "runs");
  // A scale factor no FOG has (the rates a hundredth too large): wrong references or latitude.
  auto wild = runs(t, {0, 90, 180}, 0.0, rng);
  for (CalibrationRun& r : wild)
    for (PositionMeasurement& p : r.positions) *p.rate_radps[1] *= 1.01;
  EXPECT_EQ(estimate_installation_calibration(wild).error().field, "runs");
}

}  // namespace
}  // namespace nf::dsp
