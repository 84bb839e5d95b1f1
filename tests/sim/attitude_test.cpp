// sim/attitude.hpp builds the truth from elementary rotations; these tests check that it agrees
// with the firmware's closed-form frames (dsp/math/frames.hpp, paper eq. (9) and DESIGN.md's dial).
#include "sim/attitude.hpp"

#include <gtest/gtest.h>

#include "dsp/math/frames.hpp"
#include "dsp/math/units.hpp"
#include "tests/support/matrix_near.hpp"

namespace nf::sim {
namespace {

using dsp::deg_to_rad;

struct Attitude {
  double heading, pitch, roll;
};
const Attitude kAttitudes[] = {{0.0, 0.0, 0.0},
                               {deg_to_rad(30.0), 0.0, 0.0},
                               {0.0, deg_to_rad(4.0), 0.0},
                               {0.0, 0.0, deg_to_rad(-3.0)},
                               {deg_to_rad(2.3 / 60.0), deg_to_rad(4.0), deg_to_rad(-3.0)},
                               {deg_to_rad(217.0), deg_to_rad(-11.0), deg_to_rad(8.5)},
                               {deg_to_rad(359.0), deg_to_rad(14.0), deg_to_rad(-14.0)}};

TEST(Attitude, BodyToNavIsTheTransposeOfEq9) {
  for (const Attitude& a : kAttitudes) {
    const Eigen::Matrix3d c_b_n = body_to_nav(a.heading, a.pitch, a.roll).toRotationMatrix();
    EXPECT_MATRIX_NEAR(c_b_n.transpose(), dsp::dcm_nav_to_body(a.heading, a.pitch, a.roll), 1e-15);
  }
}

TEST(Attitude, ConventionsOfDesignMd) {
  // Heading: body y points east of north by the heading.
  const Eigen::Vector3d y = body_to_nav(deg_to_rad(90.0), 0.0, 0.0) * Eigen::Vector3d::UnitY();
  EXPECT_MATRIX_NEAR(y, Eigen::Vector3d(1.0, 0.0, 0.0), 1e-15);
  // Positive pitch raises the nose (y gets an Up component).
  EXPECT_GT((body_to_nav(0.0, deg_to_rad(4.0), 0.0) * Eigen::Vector3d::UnitY()).z(), 0.0);
  // Positive roll lowers the right side (x gets a Down component).
  EXPECT_LT((body_to_nav(0.0, 0.0, deg_to_rad(3.0)) * Eigen::Vector3d::UnitX()).z(), 0.0);
  // The dial turns counter-clockwise seen from above: at 90 deg g_y points along -b_x.
  EXPECT_MATRIX_NEAR(gyro_axis_body(dsp::GyroAxis::Y, deg_to_rad(90.0)), Eigen::Vector3d(-1.0, 0.0, 0.0), 1e-15);
}

TEST(Attitude, GyroFrameAgreesWithDcmBodyToGyro) {
  const Eigen::Vector3d v(0.3, -1.7, 0.9);
  for (double dial_deg : {0.0, 45.0, 90.0, 179.9842, 224.9853, 270.9903, -33.0, 400.0}) {
    SCOPED_TRACE(dial_deg);
    const double dial = deg_to_rad(dial_deg);
    EXPECT_MATRIX_NEAR(body_to_gyro(dial, v), dsp::dcm_body_to_gyro(dial) * v, 1e-15);
    for (dsp::GyroAxis axis : dsp::kAllGyroAxes)
      EXPECT_MATRIX_NEAR(gyro_axis_body(axis, dial), dsp::gyro_axis_in_body(axis, dial), 1e-15);
  }
}

TEST(Attitude, TiltRateIsTheAngularVelocityOfTheBodyFrame) {
  // [w]x = C^T dC/dt for C = C_b^n(heading, pitch(t), roll(t)), by central differences.
  const double pitch_rate = 0.013, roll_rate = -0.021, h = 1e-5;
  for (const Attitude& a : kAttitudes) {
    const auto c = [&](double t) {
      return body_to_nav(a.heading, a.pitch + pitch_rate * t, a.roll + roll_rate * t).toRotationMatrix();
    };
    const Eigen::Matrix3d w = c(0.0).transpose() * (c(h) - c(-h)) / (2.0 * h);
    const Eigen::Vector3d expected(w(2, 1), w(0, 2), w(1, 0));
    EXPECT_MATRIX_NEAR(tilt_rate_body(pitch_rate, roll_rate, a.roll), expected, 1e-11);
  }
}

}  // namespace
}  // namespace nf::sim
