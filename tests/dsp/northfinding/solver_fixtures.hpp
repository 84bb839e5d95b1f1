#pragma once
// Test helpers: positions whose means come from model_rate (noise-free or with our own Gaussian
// noise), and a deterministic Gaussian generator that does not depend on the standard library's
// distributions (std::normal_distribution differs between implementations).

#include <array>
#include <cmath>
#include <cstdint>
#include <initializer_list>
#include <random>
#include <vector>

#include "dsp/math/units.hpp"
#include "dsp/northfinding/general_solver.hpp"
#include "dsp/northfinding/measurement.hpp"

namespace nf::dsp::test {

inline constexpr double kLatitude39 = deg_to_rad(39.1);  // the paper's test site

// Standard normal deviates by Box-Muller on std::mt19937_64 (whose output sequence the standard fixes).
class Gaussian {
 public:
  explicit Gaussian(std::uint64_t seed) : engine_(seed) {}
  double operator()() {
    if (has_spare_) {
      has_spare_ = false;
      return spare_;
    }
    const double u1 = uniform_open();
    const double u2 = uniform_open();
    const double r = std::sqrt(-2.0 * std::log(u1));
    spare_ = r * std::sin(kTwoPi * u2);
    has_spare_ = true;
    return r * std::cos(kTwoPi * u2);
  }

 private:
  double uniform_open() { return (static_cast<double>(engine_() >> 11) + 0.5) * 0x1.0p-53; }  // (0, 1)
  std::mt19937_64 engine_;
  double spare_ = 0.0;
  bool has_spare_ = false;
};

struct Truth {
  double heading_rad = 0.0;
  double pitch_rad = 0.0;
  double roll_rad = 0.0;
  double latitude_rad = kLatitude39;
  std::array<double, 3> bias_radps{};  // per axis
};

inline std::vector<double> degrees_to_rad(std::initializer_list<double> deg) {
  std::vector<double> rad;
  for (double d : deg) rad.push_back(deg_to_rad(d));
  return rad;
}

// N dial angles equally spaced from `first_rad`.
inline std::vector<double> equally_spaced_dials(int n, double first_rad = 0.0) {
  std::vector<double> dials;
  for (int i = 0; i < n; ++i) dials.push_back(first_rad + kTwoPi * i / n);
  return dials;
}

// One position per dial with the noise-free means (plus bias) of `axes`, each with sigma `sigma`.
inline std::vector<PositionMeasurement> make_positions(const Truth& truth, const std::vector<double>& dials,
                                                       const std::vector<GyroAxis>& axes, double sigma_radps,
                                                       double duration_s = 120.0) {
  std::vector<PositionMeasurement> out;
  double t = 0.0;
  for (double dial : dials) {
    PositionMeasurement p;
    p.dial_rad = dial;
    p.pitch_rad = truth.pitch_rad;
    p.roll_rad = truth.roll_rad;
    p.duration_s = duration_s;
    p.mid_time_s = t + duration_s / 2.0;
    t += duration_s + 5.0;
    for (GyroAxis a : axes) {
      p.rate_radps[axis_index(a)] =
          model_rate(a, truth.heading_rad, truth.latitude_rad, dial, truth.pitch_rad, truth.roll_rad) +
          truth.bias_radps[axis_index(a)];
      p.sigma_radps[axis_index(a)] = sigma_radps;
    }
    out.push_back(p);
  }
  return out;
}

// Adds sigma * N(0, 1) to every mean present.
inline void add_noise(std::vector<PositionMeasurement>& positions, Gaussian& gauss) {
  for (PositionMeasurement& p : positions)
    for (int a = 0; a < 3; ++a) {
      const auto i = static_cast<std::size_t>(a);
      if (p.rate_radps[i]) *p.rate_radps[i] += *p.sigma_radps[i] * gauss();
    }
}

inline SolverOptions known_latitude(double latitude_rad) {
  SolverOptions o;
  o.latitude_rad = latitude_rad;
  return o;
}

inline double heading_error(double estimate_rad, double truth_rad) { return wrap_pi(estimate_rad - truth_rad); }

// sigma of a mean of `duration_s` of white noise with this angle random walk (deg/sqrt(h)).
inline double mean_sigma(double arw_dprh, double duration_s) {
  return arw_dprh_to_radprs(arw_dprh) / std::sqrt(duration_s);
}

}  // namespace nf::dsp::test
