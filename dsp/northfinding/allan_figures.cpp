// Noise figures read off an Allan deviation curve (see allan.hpp).
#include <cmath>
#include <string>

#include "dsp/northfinding/allan.hpp"

namespace nf::dsp {
namespace {

constexpr double kFlickerFloor = 0.664;  // min adev = 0.664 * B for flicker (bias instability) noise
constexpr double kSlopeWindowDecades = 0.5;
constexpr double kWhiteSlope = -0.5;
constexpr double kSlopeTolerance = 0.1;

// Cluster-weighted least-squares slope of log(adev) against log(tau) around point i; NaN when the
// window holds fewer than two distinct taus.
double local_slope(const std::vector<AllanPoint>& c, std::size_t i) {
  double sw = 0.0, sx = 0.0, sy = 0.0, sxx = 0.0, sxy = 0.0;
  const double xi = std::log10(c[i].tau_s);
  for (const AllanPoint& p : c) {
    const double x = std::log10(p.tau_s);
    if (std::abs(x - xi) > kSlopeWindowDecades) continue;
    const double y = std::log10(p.adev);
    const double w = static_cast<double>(p.clusters > 0 ? p.clusters : 1);
    sw += w;
    sx += w * x;
    sy += w * y;
    sxx += w * x * x;
    sxy += w * x * y;
  }
  const double den = sw * sxx - sx * sx;
  return den > 1e-12 * sw * sw ? (sw * sxy - sx * sy) / den : std::nan("");
}

}  // namespace

Expected<NoiseFigures> read_noise_figures(const std::vector<AllanPoint>& curve) {
  if (curve.empty()) return make_error("curve", "empty Allan deviation curve");
  std::size_t lowest = 0;
  for (std::size_t i = 0; i < curve.size(); ++i) {
    const AllanPoint& p = curve[i];
    if (!(std::isfinite(p.tau_s) && p.tau_s > 0.0 && std::isfinite(p.adev) && p.adev > 0.0))
      return make_error("curve[" + std::to_string(i) + "]", "tau and adev must be positive finite numbers");
    if (p.adev < curve[lowest].adev) lowest = i;
  }

  double sw = 0.0, sum = 0.0;
  for (std::size_t i = 0; i < curve.size(); ++i) {
    if (!(std::abs(local_slope(curve, i) - kWhiteSlope) <= kSlopeTolerance)) continue;
    const double w = static_cast<double>(curve[i].clusters > 0 ? curve[i].clusters : 1);
    sw += w;
    sum += w * (std::log(curve[i].adev) + 0.5 * std::log(curve[i].tau_s));
  }
  if (sw == 0.0)
    return make_error("curve", "no region of slope -1/2 (white rate noise) to read the angle random walk from");

  NoiseFigures f;
  f.arw = std::exp(sum / sw);
  f.bias_instability = curve[lowest].adev / kFlickerFloor;
  f.tau_at_minimum_s = curve[lowest].tau_s;
  return f;
}

}  // namespace nf::dsp
