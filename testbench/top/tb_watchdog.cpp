// Verilator testbench of nf_watchdog (UsPerMs 1000, as nf_top): the RTL against
// nf::ref::top::Watchdog, expired_o every clock. The model states the contract as microseconds
// since the last restart (kick or off), not as the RTL's prescaler and millisecond counter.
// Stimulus: first a 2049 ms timeout run out with a tick every clock (2.05*10^6 clocks: the
// millisecond count into bit 11; expiry at tick 2049000 exactly); then --samples N clocks (default
// 4*10^6; they bound the directed case too) in phases of random settings: us_tick_i every clock,
// at 1 in 100 (the top's timebase) or in random bursts; timeouts of 1..4 ms mostly (0 = off, and up
// to 65535), changed mid-count (lowered below the count: expiry at once; raised); kicks with the key
// at random intervals around the timeout, kick_i with another value (ignored), the key on
// kick_data_i without kick_i (ignored); resets now and then.
//
//   tb_watchdog [--seed N] [--samples N] [--trace FILE.fst [--trace-from CYCLE]] [--quiet]

#include <Vnf_watchdog.h>

#include <cstdint>
#include <iostream>
#include <sstream>
#include <string>

#include "refmodel/top/watchdog.hpp"
#include "testbench/common/options.hpp"
#include "testbench/common/rng.hpp"
#include "testbench/common/scoreboard.hpp"
#include "testbench/common/testbench.hpp"

namespace {

using nf::ref::top::Watchdog;
using nf::ref::top::WatchdogInput;

std::string describe(const WatchdogInput& in) {
  std::ostringstream os;
  os << "us_tick_i " << in.us_tick << " cfg_timeout_i " << in.timeout << " kick_i " << in.kick << " kick_data_i 0x"
     << std::hex << in.kick_data;
  return os.str();
}

}  // namespace

int main(int argc, char** argv) {
  const nf::tb::Options opt = nf::tb::parse_options(argc, argv, "tb_watchdog");
  nf::tb::Testbench<Vnf_watchdog> tb(opt, argc, argv);
  nf::tb::Scoreboard sb("nf_watchdog", opt.inject_mismatch);
  nf::tb::Rng rng(opt.seed);
  Watchdog model(1000);
  for (const char* p :
       {"expired", "kick_clears", "kick_before_expiry", "wrong_value_ignored", "key_without_strobe", "off",
        "off_while_expired", "lowered_expires_at_once", "raised_mid_count", "reset", "long_timeout"}) {
    sb.declare(p);
  }
  auto& d = tb.dut();
  auto drive = [&](const WatchdogInput& in) {
    d.us_tick_i = in.us_tick;
    d.cfg_timeout_i = in.timeout;
    d.kick_i = in.kick;
    d.kick_data_i = in.kick_data;
  };
  drive(WatchdogInput{});
  tb.reset();
  const std::uint64_t clocks = opt.samples != 0 ? opt.samples : 4'000'000;
  std::uint64_t phase = 0;
  {
    // Directed first: a long timeout, 2049 ms, with a tick every clock and no kick after the first
    // clock's: the millisecond count crosses 0x7FF -> 0x800 (bits 10:0 carry into bit 11, which the
    // timeouts below, mostly 1..4 ms, never reach) and the expiry comes at tick 2049000 exactly.
    constexpr std::uint16_t kLong = 2049;
    std::uint64_t ticks = 0;
    bool first = true;
    while (!d.expired_o && tb.cycle() < clocks) {
      WatchdogInput in;
      in.us_tick = true;
      in.timeout = kLong;
      in.kick = first;
      in.kick_data = Watchdog::kKickValue;
      drive(in);
      const std::uint64_t cyc = tb.cycle();
      tb.tick();
      model.tick(in);
      sb.check(cyc, phase, [&] { return describe(in); }, {{"expired_o", d.expired_o, model.expired()}});
      if (!first) ++ticks;
      first = false;
    }
    if (d.expired_o) {
      sb.check(tb.cycle(), phase, [] { return "2049 ms without a kick"; },
               {{"directed.ticks_to_expiry", static_cast<std::int64_t>(ticks), std::int64_t{kLong} * 1000}});
      sb.cover("long_timeout");
    }
  }
  const std::uint64_t random_end = tb.cycle() + clocks;
  while (tb.cycle() < random_end) {
    ++phase;
    const int tick_kind = static_cast<int>(rng.range(0, 2));
    const double p_tick = tick_kind == 0 ? 1.0 : tick_kind == 1 ? 0.01 : rng.uniform();
    std::uint16_t timeout = rng.chance(0.1)    ? 0
                            : rng.chance(0.05) ? static_cast<std::uint16_t>(rng.range(5, 65535))
                                               : static_cast<std::uint16_t>(rng.range(1, 4));
    // Kick interval in clocks, around the time the timeout takes at this tick rate.
    const double per_ms = 1000.0 / (p_tick > 1e-3 ? p_tick : 1e-3);
    const double kick_every = per_ms * (timeout == 0 ? 2 : timeout) * (0.5 + rng.uniform());
    const double p_kick = rng.chance(0.2) ? 0.0 : 1.0 / kick_every;
    const double p_change = rng.chance(0.3) ? 1.0 / per_ms : 0.0;
    const std::uint64_t end = tb.cycle() + static_cast<std::uint64_t>(rng.range(1000, 60000));
    while (tb.cycle() < end) {
      WatchdogInput in;
      in.us_tick = rng.chance(p_tick) && (tick_kind != 2 || (tb.cycle() / 64) % 2 == 0);
      if (rng.chance(p_change)) {
        const std::uint16_t old = timeout;
        timeout = static_cast<std::uint16_t>(rng.range(0, 5));
        const std::uint64_t ms = model.us() / 1000;
        sb.cover("lowered_expires_at_once", !model.expired() && timeout != 0 && timeout < old && ms >= timeout);
        sb.cover("raised_mid_count", !model.expired() && timeout > old && ms > 0);
      }
      in.timeout = timeout;
      const double r = rng.uniform();
      if (rng.chance(p_kick)) {
        in.kick = true;
        in.kick_data = Watchdog::kKickValue;
      } else if (r < 1e-3) {
        in.kick = true;
        in.kick_data = static_cast<std::uint16_t>(rng.next());
        if (in.kick_data == Watchdog::kKickValue) in.kick_data ^= 1;
      } else {
        in.kick_data = r < 2e-3 ? Watchdog::kKickValue : static_cast<std::uint16_t>(rng.next());
      }
      drive(in);
      const bool was = model.expired();
      const std::uint64_t cyc = tb.cycle();
      tb.tick();
      model.tick(in);
      sb.check(cyc, phase, [&] { return describe(in); }, {{"expired_o", d.expired_o, model.expired()}});
      const bool key = in.kick_data == Watchdog::kKickValue;
      sb.cover("expired", !was && model.expired());
      sb.cover("kick_clears", was && in.kick && key);
      sb.cover("kick_before_expiry", !was && in.kick && key && model.us() == 0 && timeout != 0);
      sb.cover("wrong_value_ignored", was && in.kick && !key && model.expired());
      sb.cover("key_without_strobe", was && !in.kick && key && model.expired());
      sb.cover("off", timeout == 0 && in.us_tick);
      sb.cover("off_while_expired", timeout == 0 && was);
    }
    if (rng.chance(0.05)) {
      sb.cover("reset");
      drive(WatchdogInput{});
      tb.reset();
      model.reset();
    }
  }
  std::cout << "tb_watchdog: " << tb.cycle() << " cycles, " << static_cast<std::uint64_t>(tb.cycles_per_second())
            << " cycles/s\n";
  return sb.verdict(std::cout);
}
