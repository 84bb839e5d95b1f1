#pragma once
// The base's attitude and the gyro axes built from elementary rotations (Eigen quaternions), on
// purpose independent of dsp/math/frames.hpp's closed-form eq. (9): the simulation computes the
// sensors' truth this way and tests/sim/attitude_test.cpp checks that the two agree, so the
// simulation cross-checks the firmware's frames instead of repeating them.
//
// Body axes start on n with y north; yaw turns y toward east (a rotation of -heading about Up),
// then pitch about the new x raises the nose, then roll about the new y lowers the right side.
// The dial turns the gyro frame about b_z counter-clockwise seen from above (+eta about b_z).

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "dsp/math/frames.hpp"

namespace nf::sim {

// Rotation taking body coordinates to navigation (East, North, Up) coordinates.
inline Eigen::Quaterniond body_to_nav(double heading, double pitch, double roll) {
  return Eigen::AngleAxisd(-heading, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitX()) *
         Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitY());
}

// A vector given in body coordinates, in gyro-frame coordinates at dial angle `dial`.
inline Eigen::Vector3d body_to_gyro(double dial, const Eigen::Vector3d& v_body) {
  return Eigen::AngleAxisd(-dial, Eigen::Vector3d::UnitZ()) * v_body;
}

// Unit vector of gyro axis `axis` in body coordinates at dial angle `dial`.
inline Eigen::Vector3d gyro_axis_body(dsp::GyroAxis axis, double dial) {
  return Eigen::AngleAxisd(dial, Eigen::Vector3d::UnitZ()) * Eigen::Vector3d::Unit(dsp::axis_index(axis));
}

// Angular rate of the base relative to n, in body coordinates, for pitch and roll rates at the
// roll angle `roll` (heading held): w_b = pitch_rate * R_y(roll)^T x + roll_rate * y.
inline Eigen::Vector3d tilt_rate_body(double pitch_rate, double roll_rate, double roll) {
  return pitch_rate * (Eigen::AngleAxisd(-roll, Eigen::Vector3d::UnitY()) * Eigen::Vector3d::UnitX()) +
         roll_rate * Eigen::Vector3d::UnitY();
}

}  // namespace nf::sim
