#pragma once
// The slowly varying part of a gyro's bias: the flicker terms (first-order Gauss-Markov) and the
// rate random walk, advanced at a decimated rate and linearly interpolated in between.
//
// Time is cut into blocks of L samples, L = max(1, floor(rate_hz * T_min / 32)), T_min the
// shortest correlation time (0.3 s: L = 9 samples at 1 kHz). Each GM term k advances by the exact
// AR(1) step x' = phi x + sqrt(1 - phi^2) s w, phi = exp(-D_k / T_k), at its own nodes every
// m_k = max(1, floor(T_k / (32 L dt))) blocks (D_k = m_k L dt <= T_k / 32); the random walk steps
// by k sqrt(L dt) w every block. Between nodes each process is the straight line through them, so
// the mean over a sample interval is the line's value at the sample's middle. At the nodes the
// processes have exactly their continuous-time statistics; the line leaves out only the wiggle
// between nodes (a Brownian bridge), whose contribution to a mean over tau is about
// s D_k / sqrt(6 T_k tau): below 1 % of the flicker's 0.664 B for every tau >= 1 s, and far
// below the white noise (docs/simulation.md; tests/sim/flicker_test.cpp measures it).

#include <array>
#include <cstddef>
#include <cstdint>

#include "sim/flicker.hpp"
#include "sim/random.hpp"

namespace nf::sim {

class SlowDrift {
 public:
  // `terms` and `rrw_radps_per_rts` in rad/s and rad/s/sqrt(s); zero sigmas and zero RRW leave
  // the process off (next() then returns 0 and draws nothing).
  SlowDrift(const std::array<GaussMarkovTerm, kFlickerTermCount>& terms, double rrw_radps_per_rts, double rate_hz,
            std::uint64_t seed);

  bool active() const { return active_; }
  std::size_t block_samples() const { return block_; }

  // Mean of the process over the next sample interval.
  double next() {
    if (pos_ == block_) advance_block();
    const double v = start_ + slope_ * (static_cast<double>(pos_) + 0.5);
    ++pos_;
    return v;
  }

 private:
  struct Node {
    double a = 0.0, b = 0.0;  // values at the last and the next node
    double phi = 0.0, innovation = 0.0;
    double inv_m = 1.0;
    std::uint32_t m = 1, j = 0;  // blocks between nodes; blocks since the last node
  };
  void advance_block();

  NormalStream normal_;
  std::array<Node, kFlickerTermCount> gm_{};
  std::size_t gm_count_ = 0;
  double rrw_step_ = 0.0, rrw_ = 0.0;
  std::size_t block_ = 1, pos_ = 1;
  double inv_block_ = 1.0;
  double start_ = 0.0, end_ = 0.0, slope_ = 0.0;
  bool active_ = false;
};

}  // namespace nf::sim
