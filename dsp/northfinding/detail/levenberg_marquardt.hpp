#pragma once
// Internal to the general solver: Levenberg-Marquardt refinement of one starting point.

#include <Eigen/Core>

#include "dsp/northfinding/detail/solver_problem.hpp"

namespace nf::dsp::detail {

struct Fit {
  Eigen::VectorXd x;
  double chi2 = 0.0;
  int iterations = 0;
  bool converged = false;
};

// Minimises chi2 from x0. Steps are solved on the normal matrix scaled to unit diagonal (angles in
// rad and biases in rad/s differ by orders of magnitude), with Marquardt damping lambda * I that
// shrinks tenfold after a successful (strictly downhill) step and grows tenfold after a failed one.
// Converged when the undamped Gauss-Newton step would move every parameter by less than 1e-9 of its
// own scale 1/sqrt(information), or would lower chi2 by less than 1e-12 of itself (below what the
// rounding of chi2 resolves), or when not even a fully damped step lowers chi2 any more.
Fit levenberg_marquardt(const Problem& p, const Eigen::VectorXd& x0, int max_iterations);

// K wrapped to [0, 2*pi); an estimated latitude beyond +-90 deg mapped back onto the sphere
// (lat -> +-180 deg - lat with K -> K + 180 deg describes the same Earth-rate vector).
void normalize_angles(const Problem& p, Eigen::VectorXd& x);

}  // namespace nf::dsp::detail
