#pragma once
// Where the turntable goes: the coarse step of the paper's workflow (section 2.2) and the dial
// angles of each mode.

#include <optional>
#include <vector>

#include "dsp/common/expected.hpp"

namespace nf::dsp {

enum class Mode { TwoPosition, FourPosition, NPosition };

enum class FirstPositionRule {
  Paper,    // section 2.2: coarse heading within +-10 deg of 0 or 180 -> first position at 45 deg
  Optimal,  // turn so the sensitive axis starts near east-west, where eq. (2) is most sensitive
};

struct PlanOptions {
  Mode mode = Mode::TwoPosition;
  int positions = 2;  // NPosition only; 2 and 4 for the other modes
  FirstPositionRule first_position = FirstPositionRule::Paper;
  bool drift_cancelling = false;  // visit the positions forward then backward (0-180-180-0)
};

// Paper section 2.2: true when the coarse heading is within +-10 deg of 0 or of 180 deg.
bool paper_needs_first_turn(double coarse_heading_rad);

// Dial angle of the first position for the two-position mode (0 or 45 deg under the paper rule).
double first_dial_angle(FirstPositionRule rule, double coarse_heading_rad);

// The absolute dial angles to visit, in order, starting from dial 0. The two-position mode needs
// the coarse heading; the others ignore it.
Expected<std::vector<double>> plan_dial_angles(const PlanOptions& options, std::optional<double> coarse_heading_rad);

}  // namespace nf::dsp
