// Starting points of the iteration (see heading_search.hpp).
#include "dsp/northfinding/detail/heading_search.hpp"

#include <algorithm>
#include <cmath>
#include <complex>

#include <Eigen/Eigenvalues>

#include "dsp/math/earth.hpp"
#include "dsp/math/units.hpp"
#include "dsp/northfinding/detail/solver_model.hpp"

namespace nf::dsp::detail {
namespace {

constexpr double kLatitudeStepRad = deg_to_rad(1.0);
// Two grid points are neighbours across adjacent latitude rows when their headings are this close.
constexpr double kNeighbourHeadingRad = deg_to_rad(15.0);
constexpr std::size_t kMaxStarts = 8;

// Roots of sum_k p[k] z^k (p.back() != 0), as eigenvalues of the companion matrix.
Eigen::VectorXcd polynomial_roots(const std::vector<std::complex<double>>& p) {
  const auto deg = static_cast<Eigen::Index>(p.size()) - 1;
  Eigen::MatrixXcd companion = Eigen::MatrixXcd::Zero(deg, deg);
  for (Eigen::Index i = 1; i < deg; ++i) companion(i, i - 1) = 1.0;
  for (Eigen::Index i = 0; i < deg; ++i) companion(i, deg - 1) = -p[static_cast<std::size_t>(i)] / p.back();
  return Eigen::ComplexEigenSolver<Eigen::MatrixXcd>(companion, false).eigenvalues();
}

struct GridPoint {
  int row = 0;  // latitude row
  double heading = 0.0;
  double latitude = 0.0;
  double q = 0.0;
};

}  // namespace

BiasFreeQuadratic bias_free_quadratic(const Problem& p) {
  const auto nb = static_cast<std::size_t>(p.n_bias);
  std::vector<Eigen::RowVector3d> r_mean(nb, Eigen::RowVector3d::Zero());
  std::vector<double> m_mean(nb, 0.0), w_sum(nb, 0.0);
  for (const Row& row : p.rows) {
    const auto b = static_cast<std::size_t>(row.bias);
    r_mean[b] += row.weight * row.r;
    m_mean[b] += row.weight * row.value;
    w_sum[b] += row.weight;
  }
  for (std::size_t b = 0; b < nb; ++b) {
    r_mean[b] /= w_sum[b];
    m_mean[b] /= w_sum[b];
  }
  // With a drift per axis, also the part along u (the centred time) is removed: a projection onto
  // the complement of [1, u], u orthogonal to 1 under the weights.
  std::vector<Eigen::RowVector3d> r_u(nb, Eigen::RowVector3d::Zero());
  std::vector<double> m_u(nb, 0.0), uu(nb, 0.0);
  if (p.estimate_drift) {
    for (const Row& row : p.rows) {
      const auto b = static_cast<std::size_t>(row.bias);
      const double u = p.u(row);
      r_u[b] += row.weight * u * row.r;
      m_u[b] += row.weight * u * row.value;
      uu[b] += row.weight * u * u;
    }
    for (std::size_t b = 0; b < nb; ++b) {
      r_u[b] /= uu[b];
      m_u[b] /= uu[b];
    }
  }
  BiasFreeQuadratic q;
  for (const Row& row : p.rows) {
    const auto b = static_cast<std::size_t>(row.bias);
    const double u = p.u(row);
    const Eigen::Vector3d rc = (row.r - r_mean[b] - u * r_u[b]).transpose();
    const double mc = row.value - m_mean[b] - u * m_u[b];
    q.h += row.weight * rc * rc.transpose();
    q.g += row.weight * mc * rc;
    q.c += row.weight * mc * mc;
  }
  return q;
}

std::vector<double> heading_minima(const BiasFreeQuadratic& q, double latitude_rad) {
  const Eigen::Vector3d rate = earth_rate_nav(latitude_rad);
  const double wn = rate.y(), wu = rate.z();
  // q(K) = a0 + a1c cos K + a1s sin K + a2c cos 2K + a2s sin 2K.
  const double a1c = 2.0 * wn * (wu * q.h(1, 2) - q.g(1));
  const double a1s = 2.0 * wn * (q.g(0) - wu * q.h(0, 2));
  const double a2c = 0.5 * wn * wn * (q.h(1, 1) - q.h(0, 0));
  const double a2s = -wn * wn * q.h(0, 1);
  // z^2 q'(K) = d2 z^4 + d1 z^3 + conj(d1) z + conj(d2), z = exp(iK).
  const std::complex<double> d1(0.5 * a1s, 0.5 * a1c), d2(a2s, a2c);
  const double scale = std::max(std::abs(d1), std::abs(d2));
  if (!(scale > 0.0)) return {};
  std::vector<std::complex<double>> poly{std::conj(d2), std::conj(d1), 0.0, d1, d2};
  // A vanishing leading term (e.g. four equally spaced dials make H isotropic) lowers the degree;
  // the roots it would send to infinity are not on the unit circle anyway.
  while (std::abs(poly.back()) < 1e-9 * scale) poly.pop_back();

  std::vector<double> minima;
  const double curvature_floor = -1e-6 * (std::hypot(a1c, a1s) + 4.0 * std::hypot(a2c, a2s));
  for (const std::complex<double>& z : polynomial_roots(poly)) {
    // Loose test: a near-double root may leave the circle by ~sqrt(eps); extra starts are harmless.
    if (std::abs(std::abs(z) - 1.0) > 0.05) continue;
    const double k = std::arg(z);
    const double curvature =
        -a1c * std::cos(k) - a1s * std::sin(k) - 4.0 * a2c * std::cos(2.0 * k) - 4.0 * a2s * std::sin(2.0 * k);
    if (curvature < curvature_floor) continue;  // a maximum
    const double heading = wrap_two_pi(k);
    const bool seen =
        std::any_of(minima.begin(), minima.end(), [&](double m) { return std::abs(wrap_pi(m - heading)) < 1e-9; });
    if (!seen) minima.push_back(heading);
  }
  return minima;
}

std::vector<Eigen::VectorXd> starting_points(const Problem& p) {
  const BiasFreeQuadratic q = bias_free_quadratic(p);
  std::vector<Eigen::VectorXd> starts;
  if (!p.estimate_latitude) {
    for (double k : heading_minima(q, p.latitude_rad)) starts.push_back(with_best_biases(p, k, p.latitude_rad));
    if (starts.empty()) starts.push_back(with_best_biases(p, 0.0, p.latitude_rad));  // flat: refused later
    return starts;
  }

  std::vector<GridPoint> grid;
  const int rows = static_cast<int>(std::lround(2.0 * kMaxLatitudeRad / kLatitudeStepRad));
  for (int i = 0; i <= rows; ++i) {
    const double lat = -kMaxLatitudeRad + i * kLatitudeStepRad;
    for (double k : heading_minima(q, lat)) grid.push_back({i, k, lat, q(level_earth_rate(k, lat).w)});
  }
  std::vector<GridPoint> minima;
  for (const GridPoint& a : grid) {
    const bool lowest = std::none_of(grid.begin(), grid.end(), [&](const GridPoint& b) {
      return std::abs(b.row - a.row) <= 1 && std::abs(wrap_pi(b.heading - a.heading)) <= kNeighbourHeadingRad &&
             b.q < a.q;
    });
    if (lowest) minima.push_back(a);
  }
  std::sort(minima.begin(), minima.end(), [](const GridPoint& a, const GridPoint& b) { return a.q < b.q; });
  if (minima.size() > kMaxStarts) minima.resize(kMaxStarts);
  for (const GridPoint& m : minima) starts.push_back(with_best_biases(p, m.heading, m.latitude));
  if (starts.empty()) starts.push_back(with_best_biases(p, 0.0, p.latitude_rad));  // flat: refused later
  return starts;
}

}  // namespace nf::dsp::detail
