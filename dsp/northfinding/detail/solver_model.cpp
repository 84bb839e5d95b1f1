// The measurement model on the rows of a Problem (see solver_model.hpp).
#include "dsp/northfinding/detail/solver_model.hpp"

#include <cmath>
#include <vector>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>

#include "dsp/math/earth.hpp"
#include "dsp/math/frames.hpp"
#include "dsp/northfinding/detail/text.hpp"

namespace nf::dsp::detail {
namespace {

constexpr double kMinReciprocalCondition = 1e-12;
constexpr double kMaxAngleSigmaRad = 1.0;

Error latitude_unobservable(const Problem& p, const std::string& why) {
  if (!p.latitude_given) return make_error("latitude_rad", "not given, and " + why + "; give the latitude");
  return make_error("estimate_latitude", why + "; solve with the latitude known");
}

const char* const kLatitudeGeometry =
    "these positions do not observe the latitude (it needs three or more distinct dials on one "
    "horizontal axis, or two horizontal axes, and is lost near the equator on a level base)";

}  // namespace

LevelEarthRate level_earth_rate(double heading_rad, double latitude_rad) {
  const Eigen::Matrix3d yaw = dcm_nav_to_body(heading_rad, 0.0, 0.0);
  const Eigen::Vector3d rate = earth_rate_nav(latitude_rad);
  return {yaw * rate, dcm_nav_to_body_dheading(heading_rad, 0.0, 0.0) * rate, yaw * earth_rate_nav_dlat(latitude_rad)};
}

Eigen::VectorXd with_best_biases(const Problem& p, double heading_rad, double latitude_rad) {
  const Eigen::Vector3d w = level_earth_rate(heading_rad, latitude_rad).w;
  // Per axis, weighted least squares of the residuals on [1, u]; u is centred on the weighted mean
  // time, so the two normal equations are apart.
  std::vector<double> num(static_cast<std::size_t>(p.n_bias), 0.0), den(num), num_u(num), den_u(num);
  for (const Row& row : p.rows) {
    const auto b = static_cast<std::size_t>(row.bias);
    const double e = row.value - row.r.dot(w), u = p.u(row);
    num[b] += row.weight * e;
    den[b] += row.weight;
    num_u[b] += row.weight * u * e;
    den_u[b] += row.weight * u * u;
  }
  Eigen::VectorXd x(p.n_params());
  x[0] = heading_rad;
  if (p.estimate_latitude) x[1] = latitude_rad;
  for (int b = 0; b < p.n_bias; ++b) {
    const auto i = static_cast<std::size_t>(b);
    x[p.bias_param(b)] = num[i] / den[i];
    if (p.estimate_drift) x[p.drift_param(b)] = num_u[i] / den_u[i];
  }
  return x;
}

void linearize(const Problem& p, const Eigen::VectorXd& x, Eigen::VectorXd* weighted_residual,
               Eigen::MatrixXd* weighted_jacobian) {
  const LevelEarthRate e = level_earth_rate(heading_of(x), latitude_of(p, x));
  const auto n = static_cast<Eigen::Index>(p.rows.size());
  if (weighted_residual) weighted_residual->resize(n);
  if (weighted_jacobian) weighted_jacobian->setZero(n, p.n_params());
  for (Eigen::Index j = 0; j < n; ++j) {
    const Row& row = p.rows[static_cast<std::size_t>(j)];
    const double s = std::sqrt(row.weight);
    const int bias = p.bias_param(row.bias);
    const double u = p.u(row);
    const double drift = p.estimate_drift ? x[p.drift_param(row.bias)] * u : 0.0;
    if (weighted_residual) (*weighted_residual)[j] = s * (row.value - row.r.dot(e.w) - x[bias] - drift);
    if (weighted_jacobian) {
      (*weighted_jacobian)(j, 0) = s * row.r.dot(e.d_heading);
      if (p.estimate_latitude) (*weighted_jacobian)(j, 1) = s * row.r.dot(e.d_latitude);
      (*weighted_jacobian)(j, bias) = s;
      if (p.estimate_drift) (*weighted_jacobian)(j, p.drift_param(row.bias)) = s * u;
    }
  }
}

double chi_square(const Problem& p, const Eigen::VectorXd& x) {
  Eigen::VectorXd r;
  linearize(p, x, &r, nullptr);
  return r.squaredNorm();
}

double residual_rms(const Problem& p, const Eigen::VectorXd& x) {
  Eigen::VectorXd r;
  linearize(p, x, &r, nullptr);
  double sum = 0.0;
  for (Eigen::Index j = 0; j < r.size(); ++j) sum += r[j] * r[j] / p.rows[static_cast<std::size_t>(j)].weight;
  return std::sqrt(sum / static_cast<double>(r.size()));
}

Eigen::MatrixXd information(const Problem& p, const Eigen::VectorXd& x) {
  Eigen::MatrixXd j;
  linearize(p, x, nullptr, &j);
  return j.transpose() * j;
}

Eigen::MatrixXd drift_covariance(const Problem& p, const Eigen::VectorXd& x, const Eigen::MatrixXd& white_covariance,
                                 const DriftNoise& drift) {
  Eigen::MatrixXd j;
  linearize(p, x, nullptr, &j);  // rows scaled by sqrt(weight)
  const auto n = static_cast<Eigen::Index>(p.rows.size());
  // A = cov J_w^T diag(sqrt(w)): the estimate's change per unit change of each row's value.
  Eigen::MatrixXd a = white_covariance * j.transpose();
  for (Eigen::Index r = 0; r < n; ++r) a.col(r) *= std::sqrt(p.rows[static_cast<std::size_t>(r)].weight);
  Eigen::MatrixXd c = Eigen::MatrixXd::Zero(n, n);
  for (Eigen::Index r = 0; r < n; ++r)
    for (Eigen::Index k = 0; k <= r; ++k) {
      const Row& u = p.rows[static_cast<std::size_t>(r)];
      const Row& v = p.rows[static_cast<std::size_t>(k)];
      if (u.bias != v.bias) continue;
      c(r, k) = c(k, r) = drift.mean_covariance(u.t_begin_s, u.t_end_s, v.t_begin_s, v.t_end_s);
    }
  return a * c * a.transpose();
}

Expected<Eigen::MatrixXd> covariance(const Problem& p, const Eigen::MatrixXd& info) {
  const Eigen::Index n = info.rows();
  const int lat = p.estimate_latitude ? 1 : -1;
  const Error dials = make_error("positions",
                                 "the dial angles do not separate the heading from the gyro bias (too few "
                                 "distinct dials, or duplicates)");
  Eigen::VectorXd d(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    if (!(info(i, i) > 0.0)) return i == lat ? latitude_unobservable(p, kLatitudeGeometry) : dials;
    d[i] = 1.0 / std::sqrt(info(i, i));
  }
  // Scaled to unit diagonal, the matrix is singular when its columns are (nearly) dependent.
  const Eigen::MatrixXd scaled = d.asDiagonal() * info * d.asDiagonal();
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(scaled);
  if (eig.eigenvalues()[0] < kMinReciprocalCondition * eig.eigenvalues()[n - 1]) {
    const Eigen::VectorXd null = eig.eigenvectors().col(0);
    return lat >= 0 && std::abs(null[lat]) > 0.1 ? latitude_unobservable(p, kLatitudeGeometry) : dials;
  }
  const Eigen::MatrixXd scaled_inverse = scaled.ldlt().solve(Eigen::MatrixXd::Identity(n, n));
  const Eigen::MatrixXd cov = d.asDiagonal() * scaled_inverse * d.asDiagonal();
  if (std::sqrt(cov(0, 0)) > kMaxAngleSigmaRad)
    return make_error("positions", "the heading is not determined by these positions (1-sigma " +
                                       degrees(std::sqrt(cov(0, 0))) +
                                       "); with two positions, turn the sensitive axis away from north-south");
  if (lat >= 0 && std::sqrt(cov(lat, lat)) > kMaxAngleSigmaRad)
    return latitude_unobservable(p,
                                 "the latitude is not determined (1-sigma " + degrees(std::sqrt(cov(lat, lat))) + ")");
  return cov;
}

}  // namespace nf::dsp::detail
