#pragma once
// HLS kernel of the motor PWM generator: the same block as rtl/motor/nf_pwm.sv and the refmodel
// nf::ref::pwm::PwmCycle, written for Vitis HLS (xc7a35t, 10 ns): a free-running kernel
// (ap_ctrl_none, PIPELINE II=1) whose every call is one clock edge. The static variables are the
// block's registers; the outputs are written from them after the edge, so a call returns exactly
// what PwmCycle::tick() returns. Widths come from the refmodel's traits
// (refmodel/motor/pwm_traits.hpp); the integer types are nf::hls::int_t / uint_t (ap_int / ap_uint
// under the vendor tool). C simulation: pwm_test.cpp, against the refmodel, bit for bit.
//
// Not claimed: the vendor flow (run_hls.tcl) has not been run here; the C simulation runs in CTest
// (hls.csim.pwm) on the host types. Under the tool, fault_n must still pass a two-flop
// synchronizer, which the kernel models as two registers; the FPGA top would place them with
// ASYNC_REG as rtl/common/nf_sync2.sv does.

#include "nf_hls/int.hpp"
#include "refmodel/motor/pwm_traits.hpp"

namespace nf::hls::pwm {

using Traits = nf::ref::pwm::Traits;

using top_t = uint_t<Traits::kTopBits>;
using duty_t = int_t<Traits::kDutyBits>;
using dead_t = uint_t<Traits::kDeadtimeBits>;
using wd_t = uint_t<Traits::kWatchdogBits>;
using leg_t = uint_t<2>;  // bit 0 high side, bit 1 low side (LegState)

struct Config {
  top_t top;        // cfg_top_i
  dead_t deadtime;  // cfg_deadtime_i
  wd_t watchdog;    // cfg_watchdog_i (0: off)
};

struct Gates {
  bool ah, al, bh, bl;
  bool fault_latched;
  bool period_start;
  bool watchdog;
};

}  // namespace nf::hls::pwm

// Top function (global name for the vendor flow).
void pwm(const nf::hls::pwm::Config& cfg, nf::hls::pwm::duty_t duty, bool duty_valid, bool enable, bool fault_n,
         bool fault_clear, nf::hls::pwm::Gates& out);
