#pragma once
// Earth rotation seen from the navigation frame n = (East, North, Up) (DESIGN.md, paper eq. 11).

#include <Eigen/Core>
#include <cmath>

namespace nf::dsp {

// Earth's sidereal rotation rate, rad/s (15.041067 deg/h).
inline constexpr double kEarthRateRadps = 7.2921150e-5;

// Earth rate in n at geodetic latitude `lat_rad`: [0, we*cos(lat), we*sin(lat)].
inline Eigen::Vector3d earth_rate_nav(double lat_rad) {
  return {0.0, kEarthRateRadps * std::cos(lat_rad), kEarthRateRadps * std::sin(lat_rad)};
}

// d(earth_rate_nav)/d(lat).
inline Eigen::Vector3d earth_rate_nav_dlat(double lat_rad) {
  return {0.0, -kEarthRateRadps * std::sin(lat_rad), kEarthRateRadps * std::cos(lat_rad)};
}

}  // namespace nf::dsp
