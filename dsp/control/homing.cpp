#include "dsp/control/homing.hpp"

#include <cassert>
#include <cmath>

namespace nf::dsp {
namespace {

// a - b as the counter's signed difference (it wraps at 2^32).
std::int64_t count_diff(std::int32_t a, std::int32_t b) {
  return static_cast<std::int32_t>(static_cast<std::uint32_t>(a) - static_cast<std::uint32_t>(b));
}

// d reduced to (-rev/2, rev/2]: off a whole number of turns.
double off_whole_turns(std::int64_t d, std::int64_t rev) {
  std::int64_t r = d % rev;
  if (r > rev / 2) r -= rev;
  if (r <= -rev / 2) r += rev;
  return static_cast<double>(r);
}

}  // namespace

Homing::Homing(const HomingSpec& spec, const EncoderAngle& encoder) : spec_(spec), encoder_(encoder) {
  assert(spec.search_rate_radps > 0 && spec.approach_rate_radps > 0 && spec.backoff_rad > 0 && spec.max_search_rad > 0);
}

void Homing::start(PositionLoop& loop, const IndexLatch& latch, double dial_rad) {
  last_ = latch;
  edges_ = IndexEdges{};
  phase_ = Phase::kSearch;
  status_ = HomingStatus::kRunning;
  if (!command(loop, dial_rad + spec_.max_search_rad, spec_.search_rate_radps)) status_ = HomingStatus::kLoopFault;
}

bool Homing::command(PositionLoop& loop, double target_rad, double rate_radps) {
  command_updates_ = loop.status().updates;
  const double accel = spec_.accel_radps2 > 0 ? spec_.accel_radps2 : loop.spec().limits.accel_radps2;
  return loop.turn_to(target_rad, MotionLimits{rate_radps, accel});
}

// The last command's profile has ended: the loop took it (an update since) and left kMoving.
bool Homing::profile_done(const PositionLoop& loop) const {
  return loop.status().updates > command_updates_ && loop.status().state != LoopState::kMoving;
}

double Homing::scatter_counts(double rate_radps) const {
  return std::abs(rate_radps) * spec_.sample_period_s / encoder_.count_rad() + 1.0;
}

HomingStatus Homing::finish(PositionLoop& loop, HomingStatus s) {
  if (s != HomingStatus::kLoopFault) loop.release();
  status_ = s;
  return s;
}

HomingStatus Homing::update(PositionLoop& loop, const IndexLatch& latch) {
  if (status_ != HomingStatus::kRunning) return status_;
  if (loop.status().state == LoopState::kFault) return finish(loop, HomingStatus::kLoopFault);
  // A new rising edge: the latched count changed, or a latch came for the first time.
  const bool edge = latch.position != last_.position || (latch.seen && !last_.seen);
  last_.position = latch.position;
  last_.seen = last_.seen || latch.seen;
  const double rate = loop.status().rate_radps;

  switch (phase_) {
    case Phase::kSearch:
      if (edge) {
        first_latch_rad_ = encoder_.dial_unwrapped_rad(latch.position);
        phase_ = Phase::kPass;
        if (!command(loop, first_latch_rad_ + spec_.backoff_rad, spec_.search_rate_radps))
          return finish(loop, HomingStatus::kLoopFault);
      } else if (profile_done(loop)) {
        return finish(loop, HomingStatus::kNoIndex);
      }
      break;
    case Phase::kPass:
      if (profile_done(loop)) {
        phase_ = Phase::kBackoff;
        if (!command(loop, first_latch_rad_ - spec_.backoff_rad, spec_.search_rate_radps))
          return finish(loop, HomingStatus::kLoopFault);
      }
      break;
    case Phase::kBackoff:
      if (edge && rate < 0) {  // entering the mark clockwise: its cw edge
        edges_.cw = latch.position;
        edges_.cw_scatter_counts = scatter_counts(rate);
      }
      if (profile_done(loop)) {
        phase_ = Phase::kApproach;
        if (!command(loop, first_latch_rad_ + spec_.backoff_rad, spec_.approach_rate_radps))
          return finish(loop, HomingStatus::kLoopFault);
      }
      break;
    case Phase::kApproach:
      if (edge) {
        edges_.ccw = latch.position;
        edges_.ccw_scatter_counts = scatter_counts(rate);
        return finish(loop, HomingStatus::kDone);
      }
      if (profile_done(loop)) return finish(loop, HomingStatus::kNoIndex);  // seen once, not again: not to be trusted
      break;
  }
  return status_;
}

EncoderAngle homed_encoder(const EncoderAngleSpec& spec, std::int32_t ccw_edge, double index_offset_rad) {
  EncoderAngleSpec s = spec;
  s.zero_rad = 0.0;
  EncoderAngle a(s);
  // The count where the dial points at the reference: index_offset_rad before the ccw edge.
  const auto offset_counts = static_cast<std::int64_t>(std::llround(index_offset_rad / a.count_rad())) * spec.direction;
  a.set_reference(
      static_cast<std::int32_t>(static_cast<std::uint32_t>(ccw_edge) - static_cast<std::uint32_t>(offset_counts)));
  return a;
}

CrossingCheck check_crossing(const IndexEdges& e, std::int32_t latched, double rate_radps, const HomingSpec& spec,
                             const EncoderAngle& encoder) {
  const std::int64_t rev = encoder.counts_per_rev();
  const double here = std::abs(rate_radps) * spec.sample_period_s / encoder.count_rad() + 1.0;
  CrossingCheck c;
  bool first = true;
  // The edge the latch fits best (the smallest excess over its tolerance), of those its direction
  // allows: turning counter-clockwise the dial enters the mark at its ccw edge, clockwise at its cw
  // edge (when known); barely moving, either.
  const bool ccw_allowed = rate_radps > -spec.direction_rate_radps || !e.cw;
  const bool cw_allowed = rate_radps < spec.direction_rate_radps;
  auto consider = [&](std::int32_t edge, double scatter) {
    const double off = off_whole_turns(count_diff(latched, edge), rev);
    const double tol = here + scatter + spec.slip_margin_counts;
    if (first || std::abs(off) - tol < std::abs(c.off_counts) - c.tolerance_counts) {
      c.off_counts = off;
      c.tolerance_counts = tol;
      c.ok = std::abs(off) <= tol;
    }
    first = false;
  };
  if (ccw_allowed) consider(e.ccw, e.ccw_scatter_counts);
  if (e.cw && cw_allowed) consider(*e.cw, e.cw_scatter_counts);
  return c;
}

}  // namespace nf::dsp
