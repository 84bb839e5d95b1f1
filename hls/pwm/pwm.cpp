#include "pwm.hpp"

namespace nf::hls::pwm {
namespace {

// The leg states and minimum dead time of refmodel/motor/pwm_consts.json (Traits).
constexpr unsigned kOff = Traits::kLegOff, kHigh = Traits::kLegHigh, kLow = Traits::kLegLow;

// One leg's dead-time state machine at one edge (nf::ref::pwm::leg_next).
void leg_step(leg_t& state, dead_t& off, leg_t want, dead_t deadtime) {
  const dead_t dead = deadtime < Traits::kMinDeadtime ? dead_t(Traits::kMinDeadtime) : deadtime;
  leg_t next = state;
  if (state == want) {
    // holding
  } else if (state != kOff) {
    next = kOff;
  } else if (off >= dead) {
    next = want;
  }
  if (next != kOff) {
    off = 0;
  } else if (state != kOff) {
    off = 1;
  } else if (off != 255) {
    off = off + 1;
  }
  state = next;
}

}  // namespace
}  // namespace nf::hls::pwm

void pwm(const nf::hls::pwm::Config& cfg, nf::hls::pwm::duty_t duty, bool duty_valid, bool enable, bool fault_n,
         bool fault_clear, nf::hls::pwm::Gates& out) {
// The vendor tool's pragma syntax (no spaces around =): not clang-format's.
// clang-format off
#pragma HLS INTERFACE mode=ap_ctrl_none port=return
#pragma HLS INTERFACE mode=ap_stable port=cfg
#pragma HLS INTERFACE mode=ap_none port=duty
#pragma HLS INTERFACE mode=ap_none port=duty_valid
#pragma HLS INTERFACE mode=ap_none port=enable
#pragma HLS INTERFACE mode=ap_none port=fault_n
#pragma HLS INTERFACE mode=ap_none port=fault_clear
#pragma HLS INTERFACE mode=ap_none port=out
#pragma HLS DISAGGREGATE variable=cfg
#pragma HLS DISAGGREGATE variable=out
#pragma HLS PIPELINE II=1
  // clang-format on
  using namespace nf::hls::pwm;
  using nf::hls::int_t;
  using nf::hls::uint_t;

  // Registers (values after reset).
  static bool meta = true, sync = true;  // fault_n synchronizer
  static bool fault = false;
  static top_t cnt = 0;
  static bool up = false;
  static top_t top = 1;
  static top_t cmp = 0;
  static bool neg = false;
  static duty_t pending = 0;
  static bool pstart = false;
  static wd_t wd_cnt = 0;
  static bool wd = false;
  static leg_t a_state = kOff, b_state = kOff;
  static dead_t a_off = 0, b_off = 0;

  const bool line_low = !sync;
  const bool wrap = !up && cnt == 0;
  const duty_t duty_in = duty_valid ? duty : pending;
  const bool wd_trip = cfg.watchdog != 0 && wrap && !duty_valid && wd_cnt >= cfg.watchdog;
  const bool kill = line_low || fault || !enable || wd || wd_trip;

  // Gates.
  const uint_t<17> sum = uint_t<17>(cnt) + cmp;
  const leg_t sw_want = sum >= top ? leg_t(kHigh) : leg_t(kLow);
  const leg_t want_a = kill ? leg_t(kOff) : (neg ? leg_t(kLow) : sw_want);
  const leg_t want_b = kill ? leg_t(kOff) : (neg ? sw_want : leg_t(kLow));
  leg_step(a_state, a_off, want_a, cfg.deadtime);
  leg_step(b_state, b_off, want_b, cfg.deadtime);

  // Counter.
  top_t cnt_next = cnt;
  bool up_next = up;
  if (up) {
    if (uint_t<17>(cnt) + 1 >= top)
      up_next = false;
    else
      cnt_next = cnt + 1;
  } else {
    if (cnt == 0)
      up_next = true;
    else
      cnt_next = cnt - 1;
  }

  // Watchdog count and trip; fault latch.
  wd_t wd_cnt_next = wd_cnt;
  if (duty_valid || fault_clear)
    wd_cnt_next = 0;
  else if (wrap && wd_cnt != 255)
    wd_cnt_next = wd_cnt + 1;
  const bool wd_next = wd_trip || (wd && !fault_clear);
  const bool fault_next = line_low || (fault && !(fault_clear && sync));

  // The period's modulation, at its first edge.
  if (wrap) {
    const top_t top_new = cfg.top < Traits::kMinTop ? top_t(Traits::kMinTop) : cfg.top;
    // The duty stored before this edge (one written in it takes the next period).
    const uint_t<17> mag = pending < 0 ? uint_t<17>(-int_t<17>(pending)) : uint_t<17>(pending);
    top = top_new;
    cmp = mag > top_new ? top_new : top_t(mag);
    neg = pending < 0;
  }
  pending = duty_in;
  sync = meta;
  meta = fault_n;
  fault = fault_next;
  cnt = cnt_next;
  up = up_next;
  pstart = wrap;
  wd_cnt = wd_cnt_next;
  wd = wd_next;

  out.ah = a_state == kHigh;
  out.al = a_state == kLow;
  out.bh = b_state == kHigh;
  out.bl = b_state == kLow;
  out.fault_latched = fault;
  out.period_start = pstart;
  out.watchdog = wd;
}
