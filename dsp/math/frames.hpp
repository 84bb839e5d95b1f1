#pragma once
// Frames of DESIGN.md "Conventions":
//   n: East, North, Up.  b: x right, y forward (the reference direction), z up.
//   Heading K: azimuth of b_y from north, toward east. Pitch theta: about b_x, nose up positive.
//   Roll psi: about b_y, right side down positive. Order yaw -> pitch -> roll.
//   g: the gyro frame, turned by the dial angle eta about b_z, counter-clockwise seen from above:
//     g_x = cos(eta) b_x + sin(eta) b_y,  g_y = -sin(eta) b_x + cos(eta) b_y,  g_z = b_z.

#include <Eigen/Core>
#include <array>
#include <cmath>

namespace nf::dsp {

// Gyro axes a north seeker may carry. The single-FOG design uses only Y (the sensitive axis g_y).
enum class GyroAxis : int { X = 0, Y = 1, Z = 2 };
inline constexpr std::array<GyroAxis, 3> kAllGyroAxes{GyroAxis::X, GyroAxis::Y, GyroAxis::Z};
inline constexpr int axis_index(GyroAxis a) { return static_cast<int>(a); }
inline constexpr char axis_name(GyroAxis a) { return "xyz"[axis_index(a)]; }

// C_n^b of paper eq. (9): rotates a vector from n coordinates into b coordinates.
// Rows are b_x, b_y, b_z expressed in n.
inline Eigen::Matrix3d dcm_nav_to_body(double heading, double pitch, double roll) {
  const double sk = std::sin(heading), ck = std::cos(heading);
  const double st = std::sin(pitch), ct = std::cos(pitch);
  const double sp = std::sin(roll), cp = std::cos(roll);
  Eigen::Matrix3d c;
  c << cp * ck + sp * st * sk, -cp * sk + sp * st * ck, -sp * ct, ct * sk, ct * ck, st, sp * ck - cp * st * sk,
      -sp * sk - cp * st * ck, cp * ct;
  return c;
}

// d(C_n^b)/d(heading), for the solver's Jacobian.
inline Eigen::Matrix3d dcm_nav_to_body_dheading(double heading, double pitch, double roll) {
  const double sk = std::sin(heading), ck = std::cos(heading);
  const double st = std::sin(pitch), ct = std::cos(pitch);
  const double sp = std::sin(roll), cp = std::cos(roll);
  Eigen::Matrix3d d;
  d << -cp * sk + sp * st * ck, -cp * ck - sp * st * sk, 0.0, ct * ck, -ct * sk, 0.0, -sp * sk - cp * st * ck,
      -sp * ck + cp * st * sk, 0.0;
  return d;
}

// C_b^g for dial angle eta (counter-clockwise, DESIGN.md). Rows are g_x, g_y, g_z in b.
// Note: the paper's printed eq. (10) is the transpose; its tables 1-3 fit this sign (DESIGN.md).
inline Eigen::Matrix3d dcm_body_to_gyro(double dial) {
  const double s = std::sin(dial), c = std::cos(dial);
  Eigen::Matrix3d m;
  m << c, s, 0.0, -s, c, 0.0, 0.0, 0.0, 1.0;
  return m;
}

// Unit vector of gyro axis `axis` in body coordinates at dial angle `dial`.
inline Eigen::Vector3d gyro_axis_in_body(GyroAxis axis, double dial) {
  return dcm_body_to_gyro(dial).row(axis_index(axis)).transpose();
}

}  // namespace nf::dsp
