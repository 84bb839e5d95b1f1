// Verilator testbench of nf_irq (9 sources, as nf_top): the RTL against nf::ref::top::Irq. The
// combinational status_set_o and raw_o are compared in every clock before its edge (the inputs
// evaluated), irq_o after it. sys.irq_status is the testbench's w1c register (set by status_set_o,
// bits cleared by the firmware at random), so irq_o is checked the way nf_regs feeds it.
// Stimulus: --samples N clocks (default 2*10^6): one-clock events and edge levels per source at
// phase-varying rates, levels, enable changes, clears (also while an edge level stays high: no new
// event until its next rising edge), resets (some with edge levels high: no event after it).
//
//   tb_irq [--seed N] [--samples N] [--trace FILE.fst [--trace-from CYCLE]] [--quiet]

#include <Vnf_irq.h>

#include <cstdint>
#include <iostream>
#include <sstream>
#include <string>

#include "refmodel/top/irq.hpp"
#include "testbench/common/options.hpp"
#include "testbench/common/rng.hpp"
#include "testbench/common/scoreboard.hpp"
#include "testbench/common/testbench.hpp"

namespace {

using nf::ref::top::Irq;
using nf::ref::top::IrqInput;
using nf::ref::top::IrqOutput;

constexpr unsigned kN = 9;
constexpr std::uint16_t kMask = (1u << kN) - 1;

std::string describe(const IrqInput& in) {
  std::ostringstream os;
  os << std::hex << "event_i 0x" << in.event << " edge_i 0x" << in.edge << " level_i 0x" << in.level << " status_q_i 0x"
     << in.status << " enable_q_i 0x" << in.enable;
  return os.str();
}

std::uint16_t random_bits(nf::tb::Rng& rng, double p) {
  std::uint16_t v = 0;
  for (unsigned i = 0; i < kN; ++i) v = static_cast<std::uint16_t>(v | (rng.chance(p) ? 1u << i : 0u));
  return v;
}

}  // namespace

int main(int argc, char** argv) {
  const nf::tb::Options opt = nf::tb::parse_options(argc, argv, "tb_irq");
  nf::tb::Testbench<Vnf_irq> tb(opt, argc, argv);
  nf::tb::Scoreboard sb("nf_irq", opt.inject_mismatch);
  nf::tb::Rng rng(opt.seed);
  Irq model(kN);
  for (unsigned i = 0; i < kN; ++i) {
    sb.declare("event_" + std::to_string(i));
    sb.declare("edge_" + std::to_string(i));
  }
  for (const char* p : {"irq_rise", "irq_fall", "cleared_while_level_high", "level_high_at_reset_end", "reset"}) {
    sb.declare(p);
  }
  auto& d = tb.dut();
  IrqInput in;
  auto drive = [&] {
    d.event_i = in.event;
    d.edge_i = in.edge;
    d.level_i = in.level;
    d.status_q_i = in.status;
    d.enable_q_i = in.enable;
  };
  drive();
  tb.reset();
  const std::uint64_t clocks = opt.samples != 0 ? opt.samples : 2'000'000;
  std::uint64_t phase = 0;
  bool after_reset = true;
  while (tb.cycle() < clocks) {
    ++phase;
    const double p_event = rng.chance(0.5) ? 0.001 : 0.05, p_toggle = rng.chance(0.5) ? 0.002 : 0.05;
    const double p_clear = rng.chance(0.5) ? 0.01 : 0.2, p_enable = rng.chance(0.5) ? 0.0005 : 0.02;
    const std::uint64_t end = tb.cycle() + static_cast<std::uint64_t>(rng.range(100, 20000));
    while (tb.cycle() < end) {
      in.event = random_bits(rng, p_event);
      in.edge = static_cast<std::uint16_t>(in.edge ^ random_bits(rng, p_toggle));
      if (rng.chance(0.05)) in.level = random_bits(rng, 0.5);
      if (rng.chance(p_enable)) in.enable = static_cast<std::uint16_t>(rng.next());
      const auto clear = static_cast<std::uint16_t>(rng.chance(p_clear) ? rng.next() & kMask : 0u);
      drive();
      d.eval();  // the combinational outputs of this clock
      const IrqOutput o = model.outputs(in);
      const std::uint64_t cyc = tb.cycle();
      sb.check(cyc, phase, [&] { return describe(in); },
               {{"status_set_o", d.status_set_o, o.status_set}, {"raw_o", d.raw_o, o.raw}});
      for (unsigned i = 0; i < kN; ++i) {
        const std::uint16_t bit = static_cast<std::uint16_t>(1u << i);
        sb.cover("event_" + std::to_string(i), (in.event & bit) != 0);
        sb.cover("edge_" + std::to_string(i), (o.status_set & bit) != 0 && (in.event & bit) == 0);
      }
      sb.cover("cleared_while_level_high", (clear & in.edge & in.status & ~o.status_set) != 0);
      sb.cover("level_high_at_reset_end", after_reset && in.edge != 0);
      after_reset = false;
      const bool before = o.irq;
      tb.tick();
      model.tick(in);
      const bool irq = model.outputs(in).irq;
      sb.check(cyc, phase, [&] { return describe(in); }, {{"irq_o", d.irq_o, irq}});
      sb.cover("irq_rise", !before && irq);
      sb.cover("irq_fall", before && !irq);
      // The w1c register of nf_regs: a set wins over a clear in the same clock.
      in.status = static_cast<std::uint16_t>(((in.status & ~clear) | o.status_set) & kMask);
    }
    if (rng.chance(0.1)) {
      sb.cover("reset");
      in.status = 0;
      drive();
      tb.reset();
      model.reset();
      after_reset = true;
    }
  }
  std::cout << "tb_irq: " << tb.cycle() << " cycles, " << static_cast<std::uint64_t>(tb.cycles_per_second())
            << " cycles/s\n";
  return sb.verdict(std::cout);
}
