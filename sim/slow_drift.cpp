#include "sim/slow_drift.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace nf::sim {
namespace {
constexpr double kNodesPerTau = 32.0;
}  // namespace

SlowDrift::SlowDrift(const std::array<GaussMarkovTerm, kFlickerTermCount>& terms, double rrw_radps_per_rts,
                     double rate_hz, std::uint64_t seed)
    : normal_(seed) {
  assert(rate_hz > 0.0 && rrw_radps_per_rts >= 0.0);
  const double dt = 1.0 / rate_hz;
  double shortest = kFlickerShortestTauS;
  for (const GaussMarkovTerm& t : terms)
    if (t.sigma > 0.0) shortest = std::min(shortest, t.tau_s);
  block_ = static_cast<std::size_t>(std::max(1.0, std::floor(rate_hz * shortest / kNodesPerTau)));
  inv_block_ = 1.0 / static_cast<double>(block_);
  const double block_s = static_cast<double>(block_) * dt;

  for (const GaussMarkovTerm& t : terms) {
    if (!(t.sigma > 0.0)) continue;
    assert(t.tau_s > 0.0);
    Node& n = gm_[gm_count_++];
    n.m = static_cast<std::uint32_t>(std::max(1.0, std::floor(t.tau_s / (kNodesPerTau * block_s))));
    n.inv_m = 1.0 / n.m;
    const double step_over_tau = static_cast<double>(n.m) * block_s / t.tau_s;
    n.phi = std::exp(-step_over_tau);
    n.innovation = t.sigma * std::sqrt(-std::expm1(-2.0 * step_over_tau));
    n.a = t.sigma * normal_();  // stationary start
    n.b = n.phi * n.a + n.innovation * normal_();
  }
  rrw_step_ = rrw_radps_per_rts * std::sqrt(block_s);
  active_ = gm_count_ > 0 || rrw_step_ > 0.0;

  double s = rrw_;
  for (std::size_t k = 0; k < gm_count_; ++k) s += gm_[k].a;
  end_ = s;
  pos_ = block_;  // the first next() advances to the first block
}

void SlowDrift::advance_block() {
  start_ = end_;
  double s = 0.0;
  for (std::size_t k = 0; k < gm_count_; ++k) {
    Node& n = gm_[k];
    if (n.j == n.m) {
      n.a = n.b;
      n.b = n.phi * n.a + n.innovation * normal_();
      n.j = 0;
    }
    ++n.j;
    s += n.a + (n.b - n.a) * (n.j * n.inv_m);
  }
  if (rrw_step_ > 0.0) rrw_ += rrw_step_ * normal_();
  end_ = s + rrw_;
  slope_ = (end_ - start_) * inv_block_;
  pos_ = 0;
}

}  // namespace nf::sim
