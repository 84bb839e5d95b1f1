#pragma once
// Internal to the general solver: where to start the iteration, found without a heading grid.
//
// The model is linear in the biases, so chi2 minimised over them in closed form depends only on
// w(K, lat) (solver_problem.hpp) and is a quadratic form q(w) = w^T H w - 2 g^T w + c. At a fixed
// latitude, w = [-wN sin K, wN cos K, wU] makes q(K) a trigonometric polynomial of degree 2 in K:
// it has at most two minima, and its stationary points are the roots on the unit circle of a
// quartic in z = exp(iK). Solving the quartic finds all of them however close they are (the two
// symmetric solutions of a two-position set near north-south merge on any grid). With the latitude
// estimated, this is done on a 1 deg latitude grid and the local minima over (K, lat) are kept.

#include <vector>

#include <Eigen/Core>

#include "dsp/northfinding/detail/solver_problem.hpp"

namespace nf::dsp::detail {

struct BiasFreeQuadratic {
  Eigen::Matrix3d h = Eigen::Matrix3d::Zero();
  Eigen::Vector3d g = Eigen::Vector3d::Zero();
  double c = 0.0;
  double operator()(const Eigen::Vector3d& w) const { return w.dot(h * w) - 2.0 * g.dot(w) + c; }
};

// q(w) = min over the biases of chi2: rows and values centred on their bias group's weighted mean.
BiasFreeQuadratic bias_free_quadratic(const Problem& p);

// Headings in [0, 2*pi) of the local minima of q(w(K, lat)) over K at this latitude (none when q
// does not depend on K).
std::vector<double> heading_minima(const BiasFreeQuadratic& q, double latitude_rad);

// Full parameter vectors (biases at their best values) to start the iteration from, best first.
std::vector<Eigen::VectorXd> starting_points(const Problem& p);

}  // namespace nf::dsp::detail
