#pragma once
// Internal to the general solver: which of the local minima is the answer.
//
// Minima whose chi2 is within kIndistinguishableChi2 of the best are statistically
// indistinguishable (about the 95 % point of chi-square with one degree of freedom). That happens
// for two positions on one axis (K = eta1 +- a fit exactly, level or tilted) and, with the latitude
// estimated, for the mirror image of the Earth-rate vector in the turntable plane: a table that
// turns about body z measures only the in-plane part of the Earth rate, so the out-of-plane part
// +-v_z fits equally well. Level, that mirror is the other hemisphere with the same heading; tilted,
// it also moves the heading (by about 2 * tilt * tan(lat)).
// Rules, in order: a given latitude (with estimate_latitude) selects its hemisphere; minima whose
// headings agree to 0.1 sigma are one heading; two or more headings left are an ambiguity, resolved
// by the coarse heading (nearest wins) or refused without one; one heading with both hemispheres
// reports the northern one and the other in alternative_latitude_rad.

#include <cstddef>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "dsp/common/expected.hpp"
#include "dsp/northfinding/detail/levenberg_marquardt.hpp"
#include "dsp/northfinding/detail/solver_problem.hpp"

namespace nf::dsp::detail {

inline constexpr double kIndistinguishableChi2 = 4.0;

struct Choice {
  std::size_t index = 0;  // into the fits
  Eigen::MatrixXd covariance;
  bool ambiguity_resolved = false;
  std::optional<double> alternative_heading_rad;
  std::optional<double> alternative_latitude_rad;
};

// `fits`: distinct local minima, lowest chi2 first.
Expected<Choice> choose_solution(const Problem& p, const std::vector<Fit>& fits,
                                 std::optional<double> coarse_heading_rad);

}  // namespace nf::dsp::detail
