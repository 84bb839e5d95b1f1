// General solver, noise-free sweep: every heading (7.5 deg steps, so 0/90/180/270 exactly), base
// tilts from level to the +-15 deg corners, 2/4/8 positions and irregular measured dials, the
// single g_y axis and x/y/z. With noise-free means the solver must return the true heading to
// 0.1 arcsec (and, where the latitude is estimated, the true latitude).
#include <algorithm>
#include <cstdio>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "dsp/northfinding/general_solver.hpp"
#include "dsp/northfinding/plan.hpp"
#include "tests/dsp/northfinding/solver_fixtures.hpp"

namespace nf::dsp {
namespace {

using test::heading_error;
using test::kLatitude39;
using test::Truth;

const double kHeadingTolRad = arcsec_to_rad(0.1);
const double kLatitudeTolRad = arcsec_to_rad(0.1);
constexpr double kSigma = 1e-8;  // rad/s per mean; irrelevant to a noise-free answer but sets weights
constexpr std::array<double, 3> kBias{3e-6, -2e-6, 5e-7};  // rad/s, 0.6 deg/h: large next to wN

// (pitch, roll) in degrees: level, the four +-15 deg corners, the edges and a few interior points.
const std::vector<std::pair<double, double>> kTilts{{0.0, 0.0},     {15.0, 15.0}, {15.0, -15.0}, {-15.0, 15.0},
                                                    {-15.0, -15.0}, {15.0, 0.0},  {0.0, -15.0},  {4.0, -3.0},
                                                    {-7.5, 11.0},   {2.0, 9.0}};

enum class Dials { TwoPosition, Four, Eight, Irregular };

struct Config {
  std::string name;
  Dials dials;
  std::vector<GyroAxis> axes;
};

const std::vector<Config> kConfigs{
    {"2pos y", Dials::TwoPosition, {GyroAxis::Y}},
    {"2pos xyz", Dials::TwoPosition, {GyroAxis::X, GyroAxis::Y, GyroAxis::Z}},
    {"4pos y", Dials::Four, {GyroAxis::Y}},
    {"4pos xyz", Dials::Four, {GyroAxis::X, GyroAxis::Y, GyroAxis::Z}},
    {"8pos y", Dials::Eight, {GyroAxis::Y}},
    {"8pos xyz", Dials::Eight, {GyroAxis::X, GyroAxis::Y, GyroAxis::Z}},
    {"irregular y", Dials::Irregular, {GyroAxis::Y}},
    {"irregular xyz", Dials::Irregular, {GyroAxis::X, GyroAxis::Y, GyroAxis::Z}},
};

// The coarse heading the compass would give: 2 deg off the truth.
double coarse_of(double heading_rad) { return heading_rad + deg_to_rad(2.0); }

std::vector<double> dials_of(Dials d, double heading_rad) {
  switch (d) {
    case Dials::TwoPosition: {
      // The plan the instrument would follow (paper rule: 45 deg first near north-south).
      const double first = first_dial_angle(FirstPositionRule::Paper, coarse_of(heading_rad));
      return {first, first + kPi};
    }
    case Dials::Four: return test::equally_spaced_dials(4);
    case Dials::Eight: return test::equally_spaced_dials(8);
    case Dials::Irregular:
      // Measured encoder angles, neither equally spaced nor nominal.
      return test::degrees_to_rad({3.1, 51.7, 97.25, 181.4, 236.9, 300.05, 333.3});
  }
  return {};
}

// Noise-free positions; the measured tilt changes a little from dwell to dwell (base settling),
// always toward level so the corners stay within the +-15 deg limit.
std::vector<PositionMeasurement> noise_free(const Config& c, double heading_rad, double pitch_deg, double roll_deg,
                                            double latitude_rad) {
  Truth t{heading_rad, 0.0, 0.0, latitude_rad, kBias};
  std::vector<PositionMeasurement> pos = test::make_positions(t, dials_of(c.dials, heading_rad), c.axes, kSigma);
  for (std::size_t i = 0; i < pos.size(); ++i) {
    PositionMeasurement& p = pos[i];
    const double shrink = 1.0 - 0.002 * static_cast<double>(i);
    p.pitch_rad = deg_to_rad(pitch_deg) * shrink;
    p.roll_rad = deg_to_rad(roll_deg) * shrink;
    for (GyroAxis a : c.axes)
      p.rate_radps[axis_index(a)] = model_rate(a, heading_rad, latitude_rad, p.dial_rad, p.pitch_rad, p.roll_rad) +
                                    kBias[static_cast<std::size_t>(axis_index(a))];
  }
  return pos;
}

struct Worst {
  double heading_rad = 0.0;
  double latitude_rad = 0.0;
  int cases = 0;
};

// Tilt of the turntable plane from the horizontal: cos(tau) = cos(pitch) cos(roll).
double plane_tilt_rad(double pitch_deg, double roll_deg) {
  return std::acos(std::cos(deg_to_rad(pitch_deg)) * std::cos(deg_to_rad(roll_deg)));
}

// With the latitude estimated, axes in the turntable plane see only the in-plane part of the Earth
// rate: its mirror image in that plane fits as well (solution_choice.hpp). With the plane tilted by
// tau toward the equator, the mirror's latitude is 2 tau - lat (lat > 0; the same with signs flipped
// south), in the same hemisphere once tau > |lat| / 2; then only the coarse heading tells them apart. The sweep keeps
// the tilts where the hemisphere alone decides; GeneralSolverSweep.MirrorInTheSameHemisphere covers the others.
bool hemisphere_decides(double pitch_deg, double roll_deg, double latitude_rad) {
  return plane_tilt_rad(pitch_deg, roll_deg) < 0.5 * std::abs(latitude_rad);
}

void sweep(const Config& c, const std::vector<double>& headings_deg, double latitude_rad, bool estimate_latitude,
           Worst& worst) {
  for (double k_deg : headings_deg)
    for (const auto& [pitch_deg, roll_deg] : kTilts) {
      if (estimate_latitude && !hemisphere_decides(pitch_deg, roll_deg, latitude_rad)) continue;
      const double k = deg_to_rad(k_deg);
      const auto pos = noise_free(c, k, pitch_deg, roll_deg, latitude_rad);
      SolverOptions o;
      o.coarse_heading_rad = coarse_of(k);
      if (estimate_latitude) {
        o.latitude_rad = deg_to_rad(latitude_rad > 0 ? 45.0 : -45.0);  // rough: start and hemisphere
        o.estimate_latitude = true;
      } else {
        o.latitude_rad = latitude_rad;
      }
      const Expected<Solution> s = solve_heading(pos, o);
      const std::string where = c.name + " K=" + std::to_string(k_deg) + " pitch=" + std::to_string(pitch_deg) +
                                " roll=" + std::to_string(roll_deg) +
                                " lat=" + std::to_string(rad_to_deg(latitude_rad));
      ASSERT_TRUE(s) << where << ": " << s.error().field << ": " << s.error().message;
      const double err = std::abs(heading_error(s->heading_rad, k));
      EXPECT_LT(err, kHeadingTolRad) << where << ": " << rad_to_arcsec(err) << " arcsec";
      worst.heading_rad = std::max(worst.heading_rad, err);
      if (estimate_latitude) {
        const double lat_err = std::abs(s->latitude_rad - latitude_rad);
        EXPECT_TRUE(s->latitude_estimated) << where;
        EXPECT_LT(lat_err, kLatitudeTolRad) << where << ": " << rad_to_arcsec(lat_err) << " arcsec";
        worst.latitude_rad = std::max(worst.latitude_rad, lat_err);
      }
      ++worst.cases;
    }
}

std::vector<double> every(double step_deg) {
  std::vector<double> h;
  for (double k = 0.0; k < 360.0 - 1e-9; k += step_deg) h.push_back(k);
  return h;
}

void report(const char* what, const Worst& w) {
  std::printf("[ sweep    ] %s: %d cases, worst heading error %.3g arcsec, worst latitude error %.3g arcsec\n", what,
              w.cases, rad_to_arcsec(w.heading_rad), rad_to_arcsec(w.latitude_rad));
}

TEST(GeneralSolverSweep, KnownLatitudeRecoversEveryHeadingToATenthOfAnArcsecond) {
  const std::vector<double> headings = every(7.5);  // includes 0, 90, 180, 270 exactly
  ASSERT_EQ(headings.size(), 48U);
  Worst worst;
  for (const Config& c : kConfigs) sweep(c, headings, kLatitude39, false, worst);
  report("known latitude 39.1", worst);
  EXPECT_EQ(worst.cases, 48 * 10 * 8);
}

TEST(GeneralSolverSweep, KnownLatitudeOtherSites) {
  // Southern hemisphere, near the equator, far north: the Up-rate term of the tilt changes sign and size.
  Worst worst;
  for (double lat_deg : {-33.9, 0.0, 5.0, 68.0})
    for (const Config& c : kConfigs) sweep(c, every(22.5), deg_to_rad(lat_deg), false, worst);
  report("known latitude -33.9/0/5/68", worst);
}

TEST(GeneralSolverSweep, EstimatedLatitudeWhereObservable) {
  // Observable: three or more distinct dials on g_y, or two horizontal axes (x and y), even at two
  // positions. The rough latitude given only starts the search and picks the hemisphere.
  Worst worst;
  for (double lat_deg : {39.1, -51.0})
    for (const Config& c : kConfigs) {
      if (c.dials == Dials::TwoPosition && c.axes.size() == 1) continue;  // 2 means, 3 parameters
      sweep(c, every(30.0), deg_to_rad(lat_deg), true, worst);
    }
  report("estimated latitude 39.1/-51", worst);
  // 7 configurations (not 2pos y), 12 headings; 39.1 N drops the four 21 deg corners, -51 keeps all ten.
  EXPECT_EQ(worst.cases, 7 * 12 * (6 + 10));
}

TEST(GeneralSolverSweep, MirrorInTheSameHemisphereIsAnAmbiguityTheCoarseHeadingResolves) {
  // 39.1 N, pitch 15 and roll 15 (plane tilted 21.2 deg > 39.1 / 2), latitude estimated: the truth
  // and its mirror in the turntable plane fit equally well, both in the northern hemisphere, with
  // headings a few degrees apart. The solver must say so and take the one nearer the coarse heading.
  const double k = deg_to_rad(30.0);
  const Config& c = kConfigs[2];  // 4pos y
  const auto pos = noise_free(c, k, 15.0, 15.0, kLatitude39);
  SolverOptions o;
  o.latitude_rad = deg_to_rad(45.0);
  o.estimate_latitude = true;
  o.coarse_heading_rad = k;
  const Expected<Solution> truth = solve_heading(pos, o);
  ASSERT_TRUE(truth) << truth.error().message;
  EXPECT_LT(std::abs(heading_error(truth->heading_rad, k)), kHeadingTolRad);
  EXPECT_NEAR(truth->latitude_rad, kLatitude39, kLatitudeTolRad);
  EXPECT_TRUE(truth->ambiguity_resolved);
  ASSERT_TRUE(truth->alternative_heading_rad.has_value());
  const double mirror = *truth->alternative_heading_rad;
  EXPECT_GT(std::abs(heading_error(mirror, k)), deg_to_rad(1.0));

  o.coarse_heading_rad = mirror;
  const Expected<Solution> other = solve_heading(pos, o);
  ASSERT_TRUE(other) << other.error().message;
  EXPECT_LT(std::abs(heading_error(other->heading_rad, mirror)), kHeadingTolRad);
  EXPECT_GT(other->latitude_rad, 0.0);  // the mirror is northern too: the hemisphere cannot decide
  EXPECT_GT(std::abs(other->latitude_rad - kLatitude39), deg_to_rad(10.0));
  ASSERT_TRUE(other->alternative_heading_rad.has_value());
  EXPECT_LT(std::abs(heading_error(*other->alternative_heading_rad, k)), kHeadingTolRad);

  // Known latitude: the mirror has the wrong latitude, so there is no second solution.
  o.latitude_rad = kLatitude39;
  o.estimate_latitude = false;
  const Expected<Solution> known = solve_heading(pos, o);
  ASSERT_TRUE(known);
  EXPECT_LT(std::abs(heading_error(known->heading_rad, k)), kHeadingTolRad);
  EXPECT_FALSE(known->ambiguity_resolved);
}

TEST(GeneralSolverSweep, EstimatedLatitudeWithoutAHintOnALevelBaseReportsBothHemispheres) {
  // Level, g_y only: the readings see wN = we cos(lat) but not wU, so +-lat fit equally well with
  // the same heading; the northern one is reported and the other named.
  for (double k_deg : {0.0, 90.0, 200.0, 333.0}) {
    const double k = deg_to_rad(k_deg);
    const auto pos = noise_free(kConfigs[4], k, 0.0, 0.0, deg_to_rad(-39.1));
    SolverOptions o;
    const Expected<Solution> s = solve_heading(pos, o);
    ASSERT_TRUE(s) << s.error().message;
    EXPECT_LT(std::abs(heading_error(s->heading_rad, k)), kHeadingTolRad);
    EXPECT_NEAR(s->latitude_rad, deg_to_rad(39.1), kLatitudeTolRad);
    ASSERT_TRUE(s->alternative_latitude_rad.has_value());
    EXPECT_NEAR(*s->alternative_latitude_rad, deg_to_rad(-39.1), kLatitudeTolRad);
  }
}

}  // namespace
}  // namespace nf::dsp
