// Verilator testbench of nf_emif_bridge: the RTL against the cycle model nf::ref::top::EmifBridge,
// every output on every clock cycle (emif_d_o while emif_d_oe_o, reg_addr_o while reg_re_o or
// reg_we_o, reg_wdata_o while reg_we_o; the others always), driven by a bus master that follows
// the pin contract (docs/fpga-flow.md "The top") with random timing in FPGA clocks:
//   - ce_n falls 0..3 clocks before the strobe, address and data are driven 0..3 clocks before it
//     (0: with the strobe, the contract's minimum);
//   - the strobe is held its programmed width (6..13 clocks, sometimes 30..100), then for as long as
//     the master sees wait high; the master sees wait 0..3 clocks late (its own synchronizer; 3 is what the contract's
//     6 allows); a read samples emif_d_o at the end of its strobe;
//   - after the strobe, ce_n stays low 0..2 clocks and the address 0..3 clocks, and the strobe stays
//     high at least 3 clocks (the contract's idle) before the next access;
//   - accesses to another chip select (ce_n high, oe_n or we_n low, the address and data moving);
//   - a reset between accesses now and then.
// The register file is the testbench's: reads have a side effect (a pop: the value read from an
// address is its last written value + 0x1111 * the number of earlier reads of it) and the answer is
// on reg_rdata_i only in the clock after reg_re_o (random data otherwise; or, in some phases, held
// until the next read): the one-clock read latency of nf_regs, checked exactly.
// Per access the master checks: exactly one reg_re_o (read) or reg_we_o (write) clock and none for
// another chip select; its address and write data; a read's data (driven, and the value the pop
// sequence predicts, so a second pop or a write to the wrong address shows).
// Margins measured once with this master (not in the run): with wait seen up to 2 clocks late,
// programmed strobes of 5 clocks passed and of 4 failed (a read needs 3 + the lateness; the
// contract's 6 covers lateness 3); 1 idle clock between strobes passed, 0 failed (the contract: 3).
// --samples N accesses (default 10^6, about 2.2*10^7 clocks, about 2 s).
//
//   tb_emif_bridge [--seed N] [--samples N] [--trace FILE.fst [--trace-from CYCLE]] [--quiet]

#include <Vnf_emif_bridge.h>

#include <array>
#include <cstdint>
#include <deque>
#include <iostream>
#include <sstream>
#include <string>

#include "refmodel/top/emif_bridge.hpp"
#include "testbench/common/options.hpp"
#include "testbench/common/rng.hpp"
#include "testbench/common/scoreboard.hpp"
#include "testbench/common/testbench.hpp"

namespace {

using nf::ref::top::EmifBridge;
using nf::ref::top::EmifBridgeOutput;
using nf::ref::top::EmifPins;

constexpr std::size_t kAddrs = 4096;

// The register file: one clock of read latency, a pop on every read.
struct RegFile {
  std::array<std::uint16_t, kAddrs> written{};
  std::array<std::uint16_t, kAddrs> pops{};
  std::uint16_t rdata = 0;  // reg_rdata_i in this clock
  std::uint16_t answer = 0;
  bool hold = false;  // keep the answer on reg_rdata_i until the next read

  static std::uint16_t value(std::uint16_t written, std::uint16_t pops) {
    return static_cast<std::uint16_t>(written + 0x1111u * pops);
  }
  // The clock edge: the strobes as the bridge drives them in this clock.
  void edge(bool re, bool we, std::uint16_t addr, std::uint16_t wdata, nf::tb::Rng& rng) {
    const bool answered = re;
    if (re) {
      answer = value(written[addr], pops[addr]);
      ++pops[addr];
    }
    if (we) written[addr] = wdata;
    rdata = answered || hold ? answer : static_cast<std::uint16_t>(rng.next());
  }
};

class EmifBench {
 public:
  EmifBench(const nf::tb::Options& opt, int argc, char** argv)
      : tb_(opt, argc, argv), sb_("nf_emif_bridge", opt.inject_mismatch), rng_(opt.seed) {
    for (const char* p :
         {"read", "write", "foreign", "width_6", "width_long", "wait_extended", "setup_0", "setup_3",
          "ce_before_strobe", "ce_hold", "seen_late_3", "idle_3", "rdata_held", "back_to_back_same_addr", "reset"}) {
      sb_.declare(p);
    }
    reset();
  }

  void reset() {
    pins_ = EmifPins{};
    apply();
    tb_.reset();
    model_.reset();
    seen_.clear();
  }

  // One clock with the pins as they are.
  void cycle() {
    auto& d = tb_.dut();
    apply();
    d.reg_rdata_i = regs_.rdata;
    const bool re = d.reg_re_o, we = d.reg_we_o;
    const std::uint16_t addr = d.reg_addr_o, wdata = d.reg_wdata_o, rdata = regs_.rdata;
    const std::uint64_t cyc = tb_.cycle();
    tb_.tick();
    model_.tick(pins_, rdata);
    regs_.edge(re, we, addr, wdata, rng_);
    if (re) ++re_pulses_, pulse_addr_ = addr;
    if (we) ++we_pulses_, pulse_addr_ = addr, pulse_wdata_ = wdata;

    const EmifBridgeOutput o = model_.outputs(pins_);
    const bool oe = o.d_oe, any = o.reg_re || o.reg_we;
    sb_.check(cyc, index_, [&] { return describe(rdata); },
              {{"emif_wait_o", d.emif_wait_o, o.wait},
               {"emif_d_oe_o", d.emif_d_oe_o, o.d_oe},
               {"emif_d_o", oe ? d.emif_d_o : 0, oe ? o.d : 0},
               {"reg_re_o", d.reg_re_o, o.reg_re},
               {"reg_we_o", d.reg_we_o, o.reg_we},
               {"reg_addr_o", any ? d.reg_addr_o : 0, any ? o.reg_addr : 0},
               {"reg_wdata_o", o.reg_we ? d.reg_wdata_o : 0, o.reg_we ? o.reg_wdata : 0}});
    seen_.push_front(d.emif_wait_o != 0);
    if (seen_.size() > 4) seen_.pop_back();
  }

  // The master's view of wait, `late` clocks after the bridge drives it.
  bool seen_wait(unsigned late) const { return late < seen_.size() ? seen_[late] : true; }

  EmifPins& pins() { return pins_; }
  const Vnf_emif_bridge& dut() const { return tb_.dut(); }
  RegFile& regs() { return regs_; }
  nf::tb::Rng& rng() { return rng_; }
  nf::tb::Scoreboard& sb() { return sb_; }
  std::uint64_t cycles() const { return tb_.cycle(); }
  std::uint64_t index() const { return index_; }
  void start_access() {
    ++index_;
    re_pulses_ = we_pulses_ = 0;
  }
  unsigned re_pulses() const { return re_pulses_; }
  unsigned we_pulses() const { return we_pulses_; }
  std::uint16_t pulse_addr() const { return pulse_addr_; }
  std::uint16_t pulse_wdata() const { return pulse_wdata_; }

  int finish() {
    std::cout << "tb_emif_bridge: " << index_ << " accesses, " << tb_.cycle() << " cycles, "
              << static_cast<std::uint64_t>(tb_.cycles_per_second()) << " cycles/s\n";
    return sb_.verdict(std::cout);
  }

 private:
  void apply() {
    auto& d = tb_.dut();
    d.emif_ce_ni = pins_.ce_n;
    d.emif_oe_ni = pins_.oe_n;
    d.emif_we_ni = pins_.we_n;
    d.emif_a_i = pins_.a & 0xFFFu;
    d.emif_d_i = pins_.d;
  }
  std::string describe(std::uint16_t rdata) const {
    std::ostringstream os;
    os << "ce_n " << pins_.ce_n << " oe_n " << pins_.oe_n << " we_n " << pins_.we_n << " a 0x" << std::hex << pins_.a
       << " d 0x" << pins_.d << " reg_rdata_i 0x" << rdata << std::dec;
    return os.str();
  }

  nf::tb::Testbench<Vnf_emif_bridge> tb_;
  nf::tb::Scoreboard sb_;
  nf::tb::Rng rng_;
  EmifBridge model_;
  RegFile regs_;
  EmifPins pins_;
  std::deque<bool> seen_;
  std::uint64_t index_ = 0;
  unsigned re_pulses_ = 0, we_pulses_ = 0;
  std::uint16_t pulse_addr_ = 0, pulse_wdata_ = 0;
};

// The master's shadow of the register file: what its own accesses must have done.
struct Shadow {
  std::array<std::uint16_t, kAddrs> written{};
  std::array<std::uint16_t, kAddrs> pops{};
};

void access(EmifBench& b, Shadow& sh, std::uint16_t addr, std::uint16_t last_addr) {
  auto& rng = b.rng();
  auto& p = b.pins();
  const int kind = static_cast<int>(rng.range(0, 9));  // 0..4 read, 5..8 write, 9 another chip select
  const bool read = kind < 5, foreign = kind == 9;
  const std::uint16_t wdata = static_cast<std::uint16_t>(rng.next());
  b.start_access();

  if (foreign) {
    const bool oe = rng.chance(0.5);
    for (std::int64_t n = rng.range(1, 12); n > 0; --n) {
      p = EmifPins{true, !oe, oe, static_cast<std::uint16_t>(rng.next()), static_cast<std::uint16_t>(rng.next())};
      b.cycle();
    }
    p = EmifPins{true, true, true, p.a, p.d};
    for (std::int64_t n = rng.range(3, 6); n > 0; --n) b.cycle();
    b.sb().check(b.cycles(), b.index(), [] { return "an access to another chip select"; },
                 {{"foreign.reg_re_pulses", b.re_pulses(), 0}, {"foreign.reg_we_pulses", b.we_pulses(), 0}});
    b.sb().cover("foreign");
    return;
  }

  // Setup: ce_n first, then address/data, then the strobe.
  const std::int64_t ce_setup = rng.range(0, 3), a_setup = rng.range(0, 3);
  const std::int64_t setup = ce_setup > a_setup ? ce_setup : a_setup;
  for (std::int64_t n = setup; n > 0; --n) {
    p.ce_n = n > ce_setup;
    if (n <= a_setup) {
      p.a = addr;
      p.d = wdata;
    } else {
      p.a = static_cast<std::uint16_t>(rng.next());
      p.d = static_cast<std::uint16_t>(rng.next());
    }
    b.cycle();
  }
  b.sb().cover("setup_0", a_setup == 0);
  b.sb().cover("setup_3", a_setup == 3);
  b.sb().cover("ce_before_strobe", ce_setup > 0);
  b.sb().cover("back_to_back_same_addr", addr == last_addr);

  // The strobe: its programmed width, then while the master sees wait.
  const std::int64_t width = rng.chance(0.1) ? rng.range(30, 100) : rng.range(6, 13);
  const auto late = static_cast<unsigned>(rng.range(0, 3));
  p = EmifPins{false, !read, read, addr, wdata};
  std::int64_t clocks = 0;
  for (; clocks < width || b.seen_wait(late); ++clocks) b.cycle();
  b.sb().cover("width_6", width == 6);
  b.sb().cover("width_long", width >= 30);
  b.sb().cover("wait_extended", clocks > width);
  b.sb().cover("seen_late_3", late == 3);
  std::int64_t sampled_oe = 0, sampled_d = 0;
  if (read) {
    sampled_oe = b.dut().emif_d_oe_o;
    sampled_d = b.dut().emif_d_o;
  }

  // Hold and idle.
  const std::int64_t ce_hold = rng.range(0, 2), a_hold = rng.range(0, 3), idle = rng.range(3, 8);
  p.oe_n = p.we_n = true;
  for (std::int64_t n = 0; n < idle; ++n) {
    p.ce_n = n >= ce_hold;
    if (n >= a_hold) {
      p.a = static_cast<std::uint16_t>(rng.next());
      p.d = static_cast<std::uint16_t>(rng.next());
    }
    b.cycle();
  }
  b.sb().cover("ce_hold", ce_hold > 0);
  b.sb().cover("idle_3", idle == 3);
  b.sb().cover("rdata_held", b.regs().hold);

  if (read) {
    const std::uint16_t want = RegFile::value(sh.written[addr], sh.pops[addr]);
    ++sh.pops[addr];
    b.sb().check(b.cycles(), b.index(), [&] { return "read of 0x" + std::to_string(addr); },
                 {{"read.reg_re_pulses", b.re_pulses(), 1},
                  {"read.reg_we_pulses", b.we_pulses(), 0},
                  {"read.reg_addr", b.pulse_addr(), addr},
                  {"read.d_oe_when_sampled", sampled_oe, 1},
                  {"read.data", sampled_d, want}});
    b.sb().cover("read");
  } else {
    sh.written[addr] = wdata;
    b.sb().check(b.cycles(), b.index(), [&] { return "write of 0x" + std::to_string(addr); },
                 {{"write.reg_we_pulses", b.we_pulses(), 1},
                  {"write.reg_re_pulses", b.re_pulses(), 0},
                  {"write.reg_addr", b.pulse_addr(), addr},
                  {"write.reg_wdata", b.pulse_wdata(), wdata}});
    b.sb().cover("write");
  }
}

}  // namespace

int main(int argc, char** argv) {
  const nf::tb::Options opt = nf::tb::parse_options(argc, argv, "tb_emif_bridge");
  EmifBench b(opt, argc, argv);
  auto& rng = b.rng();
  Shadow shadow;
  const std::uint64_t accesses = opt.samples != 0 ? opt.samples : 1'000'000;
  std::array<std::uint16_t, 8> hot{};  // most accesses go to a few addresses: reads see the writes
  std::uint16_t last = 0xFFFF;
  while (b.index() < accesses) {
    for (auto& h : hot) h = static_cast<std::uint16_t>(rng.range(0, kAddrs - 1));
    b.regs().hold = rng.chance(0.3);
    for (std::int64_t n = rng.range(10, 500); n > 0 && b.index() < accesses; --n) {
      const auto addr = rng.chance(0.9) ? hot[static_cast<std::size_t>(rng.range(0, 7))]
                                        : static_cast<std::uint16_t>(rng.range(0, kAddrs - 1));
      access(b, shadow, addr, last);
      last = addr;
    }
    if (rng.chance(0.05)) {
      b.reset();
      b.sb().cover("reset");
    }
  }
  return b.finish();
}
