#pragma once
// Cycle model of the FPGA watchdog nf_watchdog (rtl/top/nf_watchdog.sv), stated as the contract
// (microseconds since the last restart) rather than the RTL's prescaler and millisecond counter:
//   - a kick is kick with kick_data = kKickValue (any other value is no kick); a kick, or timeout = 0
//     (off), restarts the count from zero in that clock (its us_tick does not count); a kick
//     clears expired, off keeps it;
//   - otherwise, while not expired, each us_tick counts one microsecond; expired is set at the
//     edge where floor(us / us_per_ms) reaches timeout (a timeout lowered below the count expires
//     it at once); the count stops there; expired is sticky until a kick.

#include <cstdint>

#include "refmodel/top/generated/top_consts.hpp"

namespace nf::ref::top {

struct WatchdogInput {
  bool us_tick = false;         // us_tick_i
  std::uint16_t timeout = 0;    // cfg_timeout_i (ms)
  bool kick = false;            // kick_i
  std::uint16_t kick_data = 0;  // kick_data_i
};

class Watchdog {
 public:
  static constexpr std::uint16_t kKickValue = Consts::kWdogKick;

  explicit Watchdog(std::uint32_t us_per_ms = Consts::kUsPerMs) : us_per_ms_(us_per_ms) { reset(); }
  void reset() {
    us_ = 0;
    expired_ = false;
  }
  // A write of `data` to sys.wdog_kick restarts the count.
  static constexpr bool is_kick(std::uint16_t data) { return data == kKickValue; }
  // Microseconds after a restart at which a timeout of timeout_ms expires.
  std::uint64_t expiry_us(std::uint16_t timeout_ms) const { return std::uint64_t{timeout_ms} * us_per_ms_; }
  void tick(const WatchdogInput& in) {
    const bool kick = in.kick && is_kick(in.kick_data);
    if (kick || in.timeout == 0) {
      us_ = 0;
      if (kick) expired_ = false;
    } else if (!expired_) {
      if (in.us_tick) ++us_;
      if (us_ >= expiry_us(in.timeout)) expired_ = true;  // floor(us / us_per_ms) >= timeout
    }
  }
  bool expired() const { return expired_; }
  std::uint64_t us() const { return us_; }  // microseconds counted since the last restart

 private:
  std::uint32_t us_per_ms_;
  std::uint64_t us_ = 0;
  bool expired_ = false;
};

}  // namespace nf::ref::top
