// Known answers for the frame conventions of DESIGN.md and paper eq. (9).
#include "dsp/math/frames.hpp"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "dsp/math/earth.hpp"
#include "dsp/math/units.hpp"
#include "tests/support/matrix_near.hpp"

namespace nf::dsp {
namespace {

// The rotation built independently from elementary rotations: body axes start on n (y north),
// yaw turns y toward east (clockwise from above, i.e. -heading about Up), then pitch about the new
// x raises the nose, then roll about the new y lowers the right side.
Eigen::Matrix3d body_to_nav_from_elementary(double heading, double pitch, double roll) {
  const Eigen::Matrix3d r =
      (Eigen::AngleAxisd(-heading, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitX()) *
       Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitY()))
          .toRotationMatrix();
  return r;  // columns are b_x, b_y, b_z in n
}

TEST(Frames, Eq9MatchesElementaryRotations) {
  for (double k : {0.0, 0.3, 1.7, 3.1, 4.4, 6.0})
    for (double p : {-0.26, 0.0, 0.07, 0.2})
      for (double r : {-0.26, -0.05, 0.0, 0.15}) {
        EXPECT_MATRIX_NEAR(dcm_nav_to_body(k, p, r), body_to_nav_from_elementary(k, p, r).transpose(), 1e-14);
      }
}

TEST(Frames, Eq9IsARotation) {
  const Eigen::Matrix3d c = dcm_nav_to_body(1.1, 0.2, -0.3);
  EXPECT_MATRIX_NEAR(c * c.transpose(), Eigen::Matrix3d::Identity(), 1e-15);
  EXPECT_NEAR(c.determinant(), 1.0, 1e-15);
}

TEST(Frames, HeadingIsAzimuthOfBodyYTowardEast) {
  // Level, heading 90 deg: body y points east, body x points south.
  const Eigen::Matrix3d c = dcm_nav_to_body(deg_to_rad(90.0), 0.0, 0.0);
  EXPECT_MATRIX_NEAR(c.row(1), Eigen::RowVector3d(1, 0, 0), 1e-15);
  EXPECT_MATRIX_NEAR(c.row(0), Eigen::RowVector3d(0, -1, 0), 1e-15);
}

TEST(Frames, PitchRaisesNoseRollLowersRightSide) {
  const Eigen::Matrix3d c = dcm_nav_to_body(0.0, deg_to_rad(10.0), deg_to_rad(10.0));
  EXPECT_GT(c(1, 2), 0.0);  // b_y has a positive Up component
  EXPECT_LT(c(0, 2), 0.0);  // b_x has a negative Up component
}

TEST(Frames, HeadingDerivativeMatchesFiniteDifference) {
  const double k = 0.9, p = 0.07, r = -0.05, h = 1e-6;
  const Eigen::Matrix3d fd = (dcm_nav_to_body(k + h, p, r) - dcm_nav_to_body(k - h, p, r)) / (2 * h);
  EXPECT_MATRIX_NEAR(dcm_nav_to_body_dheading(k, p, r), fd, 1e-9);
}

TEST(Frames, DialTurnsGyroCounterClockwise) {
  // A quarter turn counter-clockwise (seen from above) takes g_y from b_y to -b_x.
  EXPECT_MATRIX_NEAR(gyro_axis_in_body(GyroAxis::Y, deg_to_rad(90.0)), Eigen::Vector3d(-1, 0, 0), 1e-15);
  EXPECT_MATRIX_NEAR(gyro_axis_in_body(GyroAxis::X, deg_to_rad(90.0)), Eigen::Vector3d(0, 1, 0), 1e-15);
  EXPECT_MATRIX_NEAR(gyro_axis_in_body(GyroAxis::Z, deg_to_rad(37.0)), Eigen::Vector3d(0, 0, 1), 1e-15);
}

// Paper tables 1-3: heading about 0, pitch 4 deg, roll -3 deg, latitude about 39.1 N. The
// measured rates (deg/h) must agree with eq. (11) under DESIGN.md's dial convention to within the
// gyro's bias and noise, which the tables themselves show to be a few hundredths of a deg/h.
// Table 3 prints the last dial reading as 270.9903; every other reading sits 0.01-0.02 deg below
// its nominal angle, and only 269.9903 fits the measured rates (270.99 would put 0.21 deg/h more
// on g_y), so the printed value is taken as a typo for 269.9903.
struct PaperRow {
  double heading_arcmin, dial_deg, gx_dph, gy_dph, gz_dph;
};

TEST(Frames, PaperTables1To3FitTheConvention) {
  const PaperRow rows[] = {
      {0.0, 0.0, 0.4515, 12.2793, 8.6478},      {0.0, 179.9842, -0.4497, -12.2910, 8.6570},
      {2.3, 44.9913, 9.0055, 8.3670, 8.65738},  {2.3, 224.9853, -9.0170, -8.3736, 8.6561},
      {1.6, 89.9862, 12.2859, -0.4694, 8.6659}, {1.6, 269.9903, -12.2935, 0.4526, 8.6421},
  };
  const Eigen::Vector3d w_n = earth_rate_nav(deg_to_rad(39.1));
  for (const PaperRow& row : rows) {
    const Eigen::Vector3d w_b =
        dcm_nav_to_body(deg_to_rad(row.heading_arcmin / 60.0), deg_to_rad(4.0), deg_to_rad(-3.0)) * w_n;
    const Eigen::Vector3d w_g = dcm_body_to_gyro(deg_to_rad(row.dial_deg)) * w_b;
    SCOPED_TRACE(row.dial_deg);
    EXPECT_NEAR(radps_to_dph(w_g.x()), row.gx_dph, 0.05);
    EXPECT_NEAR(radps_to_dph(w_g.y()), row.gy_dph, 0.05);
    EXPECT_NEAR(radps_to_dph(w_g.z()), row.gz_dph, 0.05);
  }
}

}  // namespace
}  // namespace nf::dsp
