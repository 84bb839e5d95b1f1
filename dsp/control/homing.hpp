#pragma once
// Homing: the dial rests wherever it was left, so the firmware finds the encoder's index mark with
// the position loop before anything else (DESIGN.md "Workflow"), and from then on counts the dial
// from the mark (plus the calibrated index offset). No I/O: the caller reads the interpolator's
// index latch (nf_encoder_interp m_index_seen_o, m_index_position_o: the count at the last rising
// edge of the mark, sampled with sin and cos) and runs update() at every poll while homing.
//
// The mark is high over a short stretch of the dial (about half a signal period, from its start
// angle counter-clockwise); a rising edge comes where the dial enters it: at its start turning
// counter-clockwise (the "ccw edge": the edge met turning counter-clockwise, the reference), at its
// other end turning clockwise (the "cw edge"). A latched count lies up to one ADC sample of travel
// past the edge, so the edge is found in four moves:
//   1. search: counter-clockwise at search_rate for at most max_search_rad until a new latch;
//   2. pass: on to backoff_rad beyond that latch (out of the mark, however slowly the search met it);
//   3. back off: clockwise to backoff_rad before the latch, through the mark: its cw edge, latched;
//   4. approach: counter-clockwise at approach_rate (a few counts per sample): the ccw edge;
// and done: the loop is released there and the dial coasts to rest by friction (at 2 deg/s about
// 0.01 deg; whatever comes next turns it anyway). Each move follows the last as soon as its profile
// has ended (no settling between them). A search (or an approach) whose profile ends without a
// latch: kNoIndex. A new latch is a change of the latched count (or its first appearance): a clear
// of index_seen by a fault clear in the meantime does not hide it.
//
// Later crossings (check_crossing): counts can only be lost in whole signal periods (the
// interpolator's phase within a period is absolute), 65536 counts, while a crossing's count
// scatters by at most an ADC sample's travel at the crossing's rate. A latch that is not the edge of
// the crossing's direction (either edge when the dial barely moves) plus whole turns, within that
// scatter and slip_margin_counts, means counts were lost.

#include <cstdint>
#include <optional>

#include "dsp/control/encoder_angle.hpp"
#include "dsp/control/position_loop.hpp"

namespace nf::dsp {

struct HomingSpec {
  double search_rate_radps = 1.0471975511965976;     // 60 deg/s: far below the interpolator's 879 deg/s
  double accel_radps2 = 0.0;                         // 0: the loop's own
  double approach_rate_radps = 0.03490658503988659;  // 2 deg/s: 37 counts per 50-us sample
  double backoff_rad = 0.008726646259971648;         // 0.5 deg, beyond the mark (0.09 deg) and settling
  double max_search_rad = 7.5398223686155035;        // 1.2 turns
  double sample_period_s = 50e-6;    // the ADC's conversion period (the firmware sets it from enc.adc_period)
  double slip_margin_counts = 1024;  // interpolation error and noise, far below a period
  double direction_rate_radps = 0.008726646259971648;  // 0.5 deg/s: below it a crossing may be either edge
};

// What the interpolator latched.
struct IndexLatch {
  bool seen = false;          // enc.status.index_seen (sticky, cleared by enc.cmd clears)
  std::int32_t position = 0;  // enc.index_position
};

// The mark's two edges as counts, with how far each latch may lie past its edge.
struct IndexEdges {
  std::int32_t ccw = 0;
  double ccw_scatter_counts = 0;
  std::optional<std::int32_t> cw;
  double cw_scatter_counts = 0;
};

enum class HomingStatus : std::uint8_t { kIdle = 0, kRunning, kDone, kNoIndex, kLoopFault };

class Homing {
 public:
  // `encoder` converts the latched counts into the loop's angles (the loop's own encoder frame).
  Homing(const HomingSpec& spec, const EncoderAngle& encoder);

  // Starts the search from where the dial is (`dial_rad`, in the loop's frame, measured now: a loop
  // that has not run yet knows no angle); a latch already there (the dial at rest inside the mark
  // at power-on) is not an edge.
  void start(PositionLoop& loop, const IndexLatch& latch, double dial_rad);
  // One poll: the latch as read now. Moves on, or ends (kDone, kNoIndex; kLoopFault when the loop
  // latched a fault: its fault says which).
  HomingStatus update(PositionLoop& loop, const IndexLatch& latch);

  HomingStatus status() const { return status_; }
  bool running() const { return status_ == HomingStatus::kRunning; }
  // Valid once kDone.
  const IndexEdges& edges() const { return edges_; }

 private:
  enum class Phase : std::uint8_t { kSearch, kPass, kBackoff, kApproach };
  bool command(PositionLoop& loop, double target_rad, double rate_radps);
  bool profile_done(const PositionLoop& loop) const;
  double scatter_counts(double rate_radps) const;
  HomingStatus finish(PositionLoop& loop, HomingStatus s);

  HomingSpec spec_;
  EncoderAngle encoder_;
  HomingStatus status_ = HomingStatus::kIdle;
  Phase phase_ = Phase::kSearch;
  IndexLatch last_;
  std::uint64_t command_updates_ = 0;
  double first_latch_rad_ = 0;
  IndexEdges edges_;
};

// The dial's encoder frame once homed: dial angle = index_offset_rad at the ccw edge.
EncoderAngle homed_encoder(const EncoderAngleSpec& spec, std::int32_t ccw_edge, double index_offset_rad);

struct CrossingCheck {
  bool ok = false;
  double off_counts = 0;        // from the nearer edge plus whole turns
  double tolerance_counts = 0;  // what was allowed there
};
// Whether a new latch `latched`, made at `rate_radps` (positive counter-clockwise), is the edge of
// that direction (either, below spec.direction_rate_radps) plus whole turns.
CrossingCheck check_crossing(const IndexEdges& edges, std::int32_t latched, double rate_radps, const HomingSpec& spec,
                             const EncoderAngle& encoder);

}  // namespace nf::dsp
