// Covariance of interval means under flicker and rate random walk (see drift_noise.hpp).
#include "dsp/northfinding/drift_noise.hpp"

#include <cmath>

#include "dsp/math/units.hpp"

namespace nf::dsp {
namespace {

// Second antiderivatives G of the generalized autocovariances g (G'' = g, G(0) = 0):
// the double integral of g(s - t) over s in [a, b], t in [c, d] is
// G(b - c) - G(a - c) - G(b - d) + G(a - d).
double g2_log(double x) {  // g = ln|x|
  if (x == 0.0) return 0.0;
  return 0.5 * x * x * std::log(std::abs(x)) - 0.75 * x * x;
}
double g2_abs(double x) { return std::abs(x) * x * x / 6.0; }  // g = |x|

template <class G>
double box(G g, double a, double b, double c, double d) {
  return g(b - c) - g(a - c) - g(b - d) + g(a - d);
}

}  // namespace

double DriftNoise::mean_covariance(double a, double b, double c, double d) const {
  const double area = (b - a) * (d - c);
  const double flicker = bias_instability_radps * bias_instability_radps / kPi;
  const double rrw = 0.5 * rrw_radps_per_rts * rrw_radps_per_rts;
  double sum = 0.0;
  if (flicker > 0.0) sum -= flicker * box(g2_log, a, b, c, d);
  if (rrw > 0.0) sum -= rrw * box(g2_abs, a, b, c, d);
  return sum / area;
}

double allan_variance(double arw_radprs, const DriftNoise& drift, double tau_s) {
  const double b = drift.bias_instability_radps, q = drift.rrw_radps_per_rts;
  return arw_radprs * arw_radprs / tau_s + 2.0 * std::log(2.0) / kPi * b * b + q * q * tau_s / 3.0;
}

}  // namespace nf::dsp
