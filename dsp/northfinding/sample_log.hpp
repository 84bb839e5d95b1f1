#pragma once
// A sample-level record of a run: gyro rates at the gyro's rate with the dial angle and the base
// tilt known at each sample (inclinometer values held between its own, slower, samples).
// Struct of arrays, so a simulator can fill it quickly and the preprocessing can scan it.
// `position` (optional) numbers the planned position each sample belongs to, the turn to it
// included: the workflow counts its positions, so two consecutive dwells at the same dial (the
// drift-cancelling order 0-180-180-0) stay two dwells although the dial never moved between them.

#include <array>
#include <cstddef>
#include <vector>

#include "dsp/math/frames.hpp"

namespace nf::dsp {

struct SampleLog {
  std::vector<double> t_s;
  std::vector<double> dial_rad;
  std::vector<double> pitch_rad;
  std::vector<double> roll_rad;
  std::array<std::vector<double>, 3> rate_radps;  // per axis_index(); empty when the axis is absent
  std::vector<int> position;                      // empty when not recorded

  // Numbers every sample not yet numbered as position `index` (call after each position's turn
  // and dwell).
  void mark_position(int index) { position.resize(t_s.size(), index); }

  std::size_t size() const { return t_s.size(); }
  bool has(GyroAxis a) const { return !rate_radps[axis_index(a)].empty(); }

  void reserve(std::size_t n, std::array<bool, 3> axes) {
    t_s.reserve(n);
    dial_rad.reserve(n);
    pitch_rad.reserve(n);
    roll_rad.reserve(n);
    position.reserve(n);
    for (int a = 0; a < 3; ++a)
      if (axes[static_cast<std::size_t>(a)]) rate_radps[static_cast<std::size_t>(a)].reserve(n);
  }
};

}  // namespace nf::dsp
