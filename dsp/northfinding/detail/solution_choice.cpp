// Choice among the local minima (see solution_choice.hpp).
#include "dsp/northfinding/detail/solution_choice.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "dsp/math/units.hpp"
#include "dsp/northfinding/detail/solver_model.hpp"
#include "dsp/northfinding/detail/text.hpp"

namespace nf::dsp::detail {
namespace {

constexpr double kSameHeadingSigmas = 0.1;
constexpr double kSameHeadingFloorRad = 1e-9;
constexpr double kSameLatitudeRad = 1e-6;

}  // namespace

Expected<Choice> choose_solution(const Problem& p, const std::vector<Fit>& fits,
                                 std::optional<double> coarse_heading_rad) {
  const Expected<Eigen::MatrixXd> best_cov = covariance(p, information(p, fits.front().x));
  if (!best_cov) return best_cov.error();
  const double sigma = std::sqrt((*best_cov)(0, 0));
  const double chi2_limit = fits.front().chi2 * (1.0 + 1e-9) + kIndistinguishableChi2;

  std::vector<std::size_t> near;
  for (std::size_t i = 0; i < fits.size() && fits[i].chi2 <= chi2_limit; ++i) near.push_back(i);
  if (p.estimate_latitude && p.latitude_given) {
    std::vector<std::size_t> same_hemisphere;
    std::copy_if(near.begin(), near.end(), std::back_inserter(same_hemisphere),
                 [&](std::size_t i) { return fits[i].x[1] * p.latitude_rad >= 0.0; });
    if (!same_hemisphere.empty()) near = same_hemisphere;
  }

  // Group by heading; groups and their members stay in chi2 order.
  const double same_heading = std::max(kSameHeadingFloorRad, kSameHeadingSigmas * sigma);
  std::vector<std::vector<std::size_t>> groups;
  for (std::size_t i : near) {
    auto g = std::find_if(groups.begin(), groups.end(), [&](const std::vector<std::size_t>& grp) {
      return std::abs(wrap_pi(fits[grp.front()].x[0] - fits[i].x[0])) <= same_heading;
    });
    if (g == groups.end())
      groups.push_back({i});
    else
      g->push_back(i);
  }

  Choice choice;
  std::size_t chosen = 0;
  if (groups.size() > 1) {
    const auto heading = [&](std::size_t g) { return fits[groups[g].front()].x[0]; };
    if (!coarse_heading_rad)
      return make_error("coarse_heading_rad", "the positions fit two headings equally well (" + degrees(heading(0)) +
                                                  " and " + degrees(heading(1)) + "); give a coarse heading" +
                                                  (p.estimate_latitude ? " or the latitude" : "") +
                                                  ", or use more positions or axes");
    const auto miss = [&](std::size_t g) { return std::abs(wrap_pi(heading(g) - *coarse_heading_rad)); };
    for (std::size_t g = 1; g < groups.size(); ++g)
      if (miss(g) < miss(chosen)) chosen = g;
    choice.ambiguity_resolved = true;
    choice.alternative_heading_rad = heading(chosen == 0 ? 1 : 0);
  }

  const std::vector<std::size_t>& members = groups[chosen];
  choice.index = members.front();
  if (p.estimate_latitude) {
    // Both hemispheres left only when no latitude was given: report the northern one.
    const auto north = std::find_if(members.begin(), members.end(), [&](std::size_t i) { return fits[i].x[1] >= 0.0; });
    if (north != members.end()) choice.index = *north;
    for (std::size_t i : members)
      if (std::abs(fits[i].x[1] - fits[choice.index].x[1]) > kSameLatitudeRad) {
        choice.alternative_latitude_rad = fits[i].x[1];
        break;
      }
  }

  if (choice.index == 0) {
    choice.covariance = *best_cov;
  } else {
    const Expected<Eigen::MatrixXd> cov = covariance(p, information(p, fits[choice.index].x));
    if (!cov) return cov.error();
    choice.covariance = *cov;
  }
  return choice;
}

}  // namespace nf::dsp::detail
