#include "dsp/math/units.hpp"

#include <gtest/gtest.h>

#include "dsp/math/earth.hpp"

namespace nf::dsp {
namespace {

TEST(Units, EarthRateIs15Point041DegPerHour) { EXPECT_NEAR(radps_to_dph(kEarthRateRadps), 15.041067, 1e-6); }

TEST(Units, RoundTrips) {
  EXPECT_DOUBLE_EQ(rad_to_deg(deg_to_rad(123.4)), 123.4);
  EXPECT_DOUBLE_EQ(radps_to_dph(dph_to_radps(0.01)), 0.01);
  EXPECT_NEAR(arw_radprs_to_dprh(arw_dprh_to_radprs(0.005)), 0.005, 1e-18);
  EXPECT_DOUBLE_EQ(rad_to_arcsec(arcsec_to_rad(3.5)), 3.5);
}

TEST(Units, WrapTwoPiStaysInRange) {
  EXPECT_DOUBLE_EQ(wrap_two_pi(-0.5), kTwoPi - 0.5);
  EXPECT_DOUBLE_EQ(wrap_two_pi(kTwoPi + 0.25), 0.25);
  const double tiny = -1e-300;
  const double w = wrap_two_pi(tiny);
  EXPECT_GE(w, 0.0);
  EXPECT_LT(w, kTwoPi);
  EXPECT_NEAR(wrap_pi(kPi + 0.1), -kPi + 0.1, 1e-15);
}

TEST(Units, EarthRateNavComponents) {
  const Eigen::Vector3d w = earth_rate_nav(deg_to_rad(30.0));
  EXPECT_DOUBLE_EQ(w.x(), 0.0);
  EXPECT_NEAR(w.y(), kEarthRateRadps * std::sqrt(3.0) / 2.0, 1e-18);
  EXPECT_NEAR(w.z(), kEarthRateRadps * 0.5, 1e-18);
}

}  // namespace
}  // namespace nf::dsp
