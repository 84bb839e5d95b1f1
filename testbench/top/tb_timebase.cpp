// Verilator testbench of nf_timebase (ClkPerUs 100, as nf_top): the RTL against the cycle model
// nf::ref::top::Timebase, time_o and us_tick_o every clock, and against the closed form of the
// contract (n edges after reset: time_o = n / 100, us_tick_o high when n is a non-zero multiple
// of 100). --samples N clocks (default 10^7): no reset until the count has passed 2^16 us (the
// first 6.6*10^6 clocks: the carry into bit 16), then a reset of 1..5 clocks at random times
// (about every 10^5 clocks, so in every phase of the prescaler). Not covered: bits 31:17 and the
// 32-bit wrap (2^32 microseconds, 4.3*10^11 clocks); formal.timebase proves them.
//
//   tb_timebase [--seed N] [--samples N] [--trace FILE.fst [--trace-from CYCLE]] [--quiet]

#include <Vnf_timebase.h>

#include <cstdint>
#include <iostream>
#include <string>

#include "refmodel/top/timebase.hpp"
#include "testbench/common/options.hpp"
#include "testbench/common/rng.hpp"
#include "testbench/common/scoreboard.hpp"
#include "testbench/common/testbench.hpp"

namespace {
constexpr std::uint64_t kClkPerUs = nf::ref::top::Consts::kClkPerUs;  // the RTL's default, as nf_top
constexpr std::uint32_t kLongRunUs = 1u << 16;
}  // namespace

int main(int argc, char** argv) {
  const nf::tb::Options opt = nf::tb::parse_options(argc, argv, "tb_timebase");
  nf::tb::Testbench<Vnf_timebase> tb(opt, argc, argv);
  nf::tb::Scoreboard sb("nf_timebase", opt.inject_mismatch);
  nf::tb::Rng rng(opt.seed);
  nf::ref::top::Timebase model(kClkPerUs);
  for (const char* p : {"us_tick", "reset", "reset_mid_us", "time_1000", "time_65536"}) sb.declare(p);
  tb.reset();
  std::uint64_t since_reset = 0, resets = 0;
  const std::uint64_t clocks = opt.samples != 0 ? opt.samples : 10'000'000;
  auto& d = tb.dut();
  while (tb.cycle() < clocks) {
    // No reset until the count has passed 2^16 us (6.6*10^6 clocks: bits 15:0 carry into bit 16).
    const bool long_run = resets == 0 && model.time() <= kLongRunUs;
    if (!long_run && rng.chance(1e-5)) {
      sb.cover("reset");
      sb.cover("reset_mid_us", since_reset % kClkPerUs != 0);
      tb.reset(static_cast<unsigned>(rng.range(1, 5)));
      model.reset();
      since_reset = 0;
      ++resets;
      continue;
    }
    const std::uint64_t cyc = tb.cycle();
    tb.tick();
    model.tick();
    ++since_reset;
    sb.check(cyc, resets, [] { return "free running"; },
             {{"time_o", d.time_o, model.time()},
              {"us_tick_o", d.us_tick_o, model.us_tick()},
              {"closed_form.time_o", d.time_o, static_cast<std::int64_t>(since_reset / kClkPerUs)},
              {"closed_form.us_tick_o", d.us_tick_o, since_reset % kClkPerUs == 0}});
    sb.cover("us_tick", model.us_tick());
    sb.cover("time_1000", model.time() >= 1000);
    sb.cover("time_65536", model.time() >= kLongRunUs);
  }
  std::cout << "tb_timebase: " << tb.cycle() << " cycles, " << resets << " resets, "
            << static_cast<std::uint64_t>(tb.cycles_per_second()) << " cycles/s\n";
  return sb.verdict(std::cout);
}
