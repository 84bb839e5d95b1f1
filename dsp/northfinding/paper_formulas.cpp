// The paper's closed-form solutions mapped to DESIGN.md conventions.
//
// Our model (level base, dial eta counter-clockwise): g_y reads wN*cos(K - eta) + bias, i.e. the
// sensitive axis points at azimuth K - eta. With a = K - eta_1 (azimuth of the axis at position 1):
//   eq. (1):  w1 = wN cos(a) + e1,  w2 = wN cos(a + 180) + e2 = -wN cos(a) + e2   (as printed);
//   eq. (2):  a = +-arccos((w1 - w2) / (2 wN)), K = eta_1 + a;
//   eq. (8):  dials eta_1 + 0, 90, 180, 270 (CCW) read wN*{cos a, sin a, -cos a, -sin a}, so
//             w1 - w3 = 2 wN cos(a), w2 - w4 = 2 wN sin(a), K = eta_1 + atan2(w2 - w4, w1 - w3).
//             The paper prints atan((w4 - w2)/(w1 - w3)): its positions turn the other way (its
//             eq. 10 is transposed, its eq. 3 has sign typos), so its w2 is our w4; atan2 gives the
//             quadrant that atan leaves open.
//   eq. (15): with the axis raised by theta at position 1, w1 = wN cos(theta) cos(a) + wU sin(theta)
//             and at position 2 (dial + 180) exactly -(that), so
//             cos(a) = (w1 - w2 - 2 wU sin(theta)) / (2 wN cos(theta)).
//             The paper writes k = arcsin((w1 - w2 + 2 wU sin(theta)) / (2 wN cos(theta))): its
//             eq. (13) measures k a quarter turn from our a (sin k = cos a) and counts theta
//             positive when the axis dips (its -wU sin(theta) term); both substitutions give ours.
// The arccos forms leave the sign of a open; the paper's coarse step supplies it: we take the
// candidate nearest the coarse heading. Arguments of arccos are clamped to [-1, 1] (noise can push
// |w1 - w2| past 2 wN when the axis is near north-south).
#include "dsp/northfinding/paper_formulas.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "dsp/math/earth.hpp"
#include "dsp/math/frames.hpp"
#include "dsp/math/units.hpp"

namespace nf::dsp::paper {
namespace {

double clamped_arccos(double x) { return std::acos(std::clamp(x, -1.0, 1.0)); }

// K = eta_1 +- a: the candidate nearest the coarse heading.
double resolve_sign(double dial1_rad, double a, double coarse_heading_rad) {
  const double plus = wrap_two_pi(dial1_rad + a);
  const double minus = wrap_two_pi(dial1_rad - a);
  return std::abs(wrap_pi(plus - coarse_heading_rad)) <= std::abs(wrap_pi(minus - coarse_heading_rad)) ? plus : minus;
}

std::string field(std::size_t i, const char* member) { return "positions[" + std::to_string(i) + "]." + member; }

}  // namespace

double two_position_eq2(double w1, double w2, double latitude_rad, double dial1_rad, double coarse_heading_rad) {
  const double wn = earth_rate_nav(latitude_rad).y();
  return resolve_sign(dial1_rad, clamped_arccos((w1 - w2) / (2.0 * wn)), coarse_heading_rad);
}

double two_position_tilted_eq15(double w1, double w2, double latitude_rad, double pitch_rad, double dial1_rad,
                                double coarse_heading_rad) {
  const Eigen::Vector3d w = earth_rate_nav(latitude_rad);
  const double c = (w1 - w2 - 2.0 * w.z() * std::sin(pitch_rad)) / (2.0 * w.y() * std::cos(pitch_rad));
  return resolve_sign(dial1_rad, clamped_arccos(c), coarse_heading_rad);
}

double sensitive_axis_elevation(double dial_rad, double pitch_rad, double roll_rad) {
  // Up in body coordinates is the third column of C_n^b (eq. 9), independent of the heading.
  const Eigen::Vector3d up_in_body = dcm_nav_to_body(0.0, pitch_rad, roll_rad).col(2);
  const double s = gyro_axis_in_body(GyroAxis::Y, dial_rad).dot(up_in_body);
  return std::asin(std::clamp(s, -1.0, 1.0));
}

double four_position_eq8(double w1, double w2, double w3, double w4, double dial1_rad) {
  return wrap_two_pi(dial1_rad + std::atan2(w2 - w4, w1 - w3));
}

Expected<double> paper_heading(const std::vector<PositionMeasurement>& positions, double latitude_rad,
                               std::optional<double> coarse_heading_rad, bool tilt_compensated) {
  const std::size_t n = positions.size();
  if (n != 2 && n != 4)
    return make_error("positions", "the paper's formulas take 2 or 4 positions, got " + std::to_string(n));
  std::vector<double> w(n);
  for (std::size_t i = 0; i < n; ++i) {
    const PositionMeasurement& p = positions[i];
    if (!p.has(GyroAxis::Y)) return make_error(field(i, "rate.y"), "the paper's formulas need the g_y mean");
    w[i] = *p.rate_radps[axis_index(GyroAxis::Y)];
    if (!std::isfinite(w[i])) return make_error(field(i, "rate.y"), "not a finite number");
    if (!std::isfinite(p.dial_rad)) return make_error(field(i, "dial"), "not a finite number");
  }
  const PositionMeasurement& first = positions.front();
  if (n == 4) return four_position_eq8(w[0], w[1], w[2], w[3], first.dial_rad);

  if (!std::isfinite(latitude_rad) || std::abs(latitude_rad) >= kPi / 2.0)
    return make_error("latitude_rad", "needs a finite latitude strictly between -90 and 90 deg");
  if (!coarse_heading_rad || !std::isfinite(*coarse_heading_rad))
    return make_error("coarse_heading_rad", "the two-position formulas need a coarse heading for the sign");
  if (!tilt_compensated) return two_position_eq2(w[0], w[1], latitude_rad, first.dial_rad, *coarse_heading_rad);
  if (!std::isfinite(first.pitch_rad)) return make_error(field(0, "pitch"), "not a finite number");
  if (!std::isfinite(first.roll_rad)) return make_error(field(0, "roll"), "not a finite number");
  const double elevation = sensitive_axis_elevation(first.dial_rad, first.pitch_rad, first.roll_rad);
  return two_position_tilted_eq15(w[0], w[1], latitude_rad, elevation, first.dial_rad, *coarse_heading_rad);
}

}  // namespace nf::dsp::paper
