// Dial plans: the paper's coarse step (section 2.2) and the position sets of each mode.
#include "dsp/northfinding/plan.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "dsp/math/units.hpp"

namespace nf::dsp {
namespace {

constexpr double kPaperWindowRad = deg_to_rad(10.0);
// Slack on the +-10 deg comparison so that a coarse heading of exactly 10, 170, 190 or 350 deg is
// inside the window despite the rounding of wrap and subtraction (1e-12 rad = 2e-7 arcsec).
constexpr double kWindowSlackRad = 1e-12;
constexpr int kMaxPositions = 360;

std::vector<double> equally_spaced(int n, double first) {
  std::vector<double> dials;
  dials.reserve(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) dials.push_back(wrap_two_pi(first + kTwoPi * i / n));
  return dials;
}

}  // namespace

bool paper_needs_first_turn(double coarse_heading_rad) {
  // The paper compares the coarse heading of the sensitive axis at dial 0; under DESIGN.md the
  // sensitive axis at dial eta points at azimuth K - eta, so at dial 0 that is the heading K.
  const double k = wrap_two_pi(coarse_heading_rad);
  const double from_north = std::min(k, kTwoPi - k);
  const double from_south = std::abs(k - kPi);
  return std::min(from_north, from_south) <= kPaperWindowRad + kWindowSlackRad;
}

double first_dial_angle(FirstPositionRule rule, double coarse_heading_rad) {
  switch (rule) {
    case FirstPositionRule::Paper: return paper_needs_first_turn(coarse_heading_rad) ? deg_to_rad(45.0) : 0.0;
    case FirstPositionRule::Optimal:
      // Sensitive axis at azimuth K - eta1 = +90 deg (east): there |d(K)/d(w1 - w2)| of eq. (2) is
      // smallest (1 / (2 wN |sin(K - eta1)|)), and the two arccos branches are 180 deg apart, so a
      // coarse heading good to +-90 deg picks the right one.
      return wrap_two_pi(coarse_heading_rad - kPi / 2.0);
  }
  return 0.0;
}

Expected<std::vector<double>> plan_dial_angles(const PlanOptions& options, std::optional<double> coarse_heading_rad) {
  std::vector<double> dials;
  switch (options.mode) {
    case Mode::TwoPosition: {
      if (!coarse_heading_rad) return make_error("coarse_heading_rad", "the two-position mode needs a coarse heading");
      if (!std::isfinite(*coarse_heading_rad)) return make_error("coarse_heading_rad", "not a finite number");
      const double first = first_dial_angle(options.first_position, *coarse_heading_rad);
      dials = {first, wrap_two_pi(first + kPi)};
      break;
    }
    case Mode::FourPosition: dials = equally_spaced(4, 0.0); break;
    case Mode::NPosition:
      if (options.positions < 2 || options.positions > kMaxPositions)
        return make_error("positions", "the N-position mode needs 2 to " + std::to_string(kMaxPositions) +
                                           " positions, got " + std::to_string(options.positions));
      dials = equally_spaced(options.positions, 0.0);
      break;
  }
  if (options.drift_cancelling) {
    // Forward then backward (0-180-180-0): every dial's time centroid is the middle of the run, so
    // a bias drifting linearly in time adds the same amount to every dial's mean and the constant-
    // bias fit absorbs it.
    dials.insert(dials.end(), dials.rbegin(), dials.rend());
  }
  return dials;
}

}  // namespace nf::dsp
