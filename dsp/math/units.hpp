#pragma once
// Unit conversions. Inside code everything is SI (rad, rad/s, s); these convert at the edges
// (CLI, files, frames), where fields carry their unit in the name (heading_deg, rate_dph).

#include <cmath>

namespace nf::dsp {

inline constexpr double kPi = 3.14159265358979323846;
inline constexpr double kTwoPi = 2.0 * kPi;

inline constexpr double kRadPerDeg = kPi / 180.0;
inline constexpr double kDegPerRad = 180.0 / kPi;
inline constexpr double kArcsecPerRad = kDegPerRad * 3600.0;
inline constexpr double kSecondsPerHour = 3600.0;

constexpr double deg_to_rad(double deg) { return deg * kRadPerDeg; }
constexpr double rad_to_deg(double rad) { return rad * kDegPerRad; }
constexpr double rad_to_arcsec(double rad) { return rad * kArcsecPerRad; }
constexpr double arcsec_to_rad(double arcsec) { return arcsec / kArcsecPerRad; }

// Angular rate: degrees per hour <-> rad/s.
constexpr double dph_to_radps(double dph) { return dph * kRadPerDeg / kSecondsPerHour; }
constexpr double radps_to_dph(double radps) { return radps * kDegPerRad * kSecondsPerHour; }

// Angle random walk: deg/sqrt(h) <-> rad/sqrt(s).
inline double arw_dprh_to_radprs(double dprh) { return dph_to_radps(dprh) * std::sqrt(kSecondsPerHour); }
inline double arw_radprs_to_dprh(double radprs) { return radps_to_dph(radprs) / std::sqrt(kSecondsPerHour); }

// Rate random walk: deg/h/sqrt(h) -> rad/s/sqrt(s).
inline double rrw_dphprh_to_radps_per_rts(double dphprh) { return dph_to_radps(dphprh) / std::sqrt(kSecondsPerHour); }

// Wrap an angle to [0, 2*pi).
inline double wrap_two_pi(double rad) {
  double r = std::fmod(rad, kTwoPi);
  if (r < 0.0) r += kTwoPi;
  if (r >= kTwoPi) r -= kTwoPi;  // fmod of a tiny negative number can round up to 2*pi
  return r;
}

// Wrap an angle to [-pi, pi).
inline double wrap_pi(double rad) { return wrap_two_pi(rad + kPi) - kPi; }

}  // namespace nf::dsp
