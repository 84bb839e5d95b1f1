// Verilator testbench of nf_fifo (12-bit words, 8 deep here): the RTL against the cycle model
// nf::ref::serial::Fifo, every output on every clock cycle. Directed: the FIFO filled by words that
// carry a receiver's error flags (no overrun: the field failure mode), a write into a full FIFO in
// the clock of a read (stored, no overrun), an overrun in the clock of clear_overrun_i (the flag
// stays set), the gap bit after a loss. Randomised: --samples N clocks (default 2*10^6) of write and
// read probabilities that change in phases (bursts, stalls, overruns).
//
//   tb_fifo [--seed N] [--samples N] [--trace FILE.fst [--trace-from CYCLE]] [--quiet]

#include <Vnf_fifo.h>

#include <cstdint>
#include <iostream>
#include <sstream>
#include <string>

#include "refmodel/serial/fifo.hpp"
#include "testbench/common/options.hpp"
#include "testbench/common/rng.hpp"
#include "testbench/common/scoreboard.hpp"
#include "testbench/common/testbench.hpp"

namespace {

using nf::ref::serial::Fifo;
using nf::ref::serial::FifoInput;
using nf::ref::serial::FifoOutput;

constexpr unsigned kWidth = 12, kDepthLog2 = 3;  // as rtl/serial/CMakeLists.txt verilates it

class FifoBench {
 public:
  FifoBench(const nf::tb::Options& opt, int argc, char** argv)
      : tb_(opt, argc, argv), sb_("nf_fifo", opt.inject_mismatch), rng_(opt.seed), model_(kDepthLog2, kWidth, 16) {
    for (const char* p : {"full", "overrun", "write_full_with_read", "overrun_while_clearing", "gap", "empty_read"}) {
      sb_.declare(p);
    }
    tb_.reset();
    model_.reset();
  }

  void cycle(const FifoInput& in) {
    auto& d = tb_.dut();
    d.wr_valid_i = in.wr_valid;
    d.wr_data_i = static_cast<std::uint16_t>(in.wr_data);
    d.rd_ready_i = in.rd_ready;
    d.clear_overrun_i = in.clear_overrun;
    const FifoOutput before = model_.output();
    const std::uint64_t cyc = tb_.cycle();
    tb_.tick();
    const FifoOutput& o = model_.tick(in);
    const bool any = o.rd_valid;  // rd_data_o and rd_gap_o are meaningful while rd_valid_o
    sb_.check(cyc, cyc, [&] { return describe(in); },
              {{"rd_valid_o", d.rd_valid_o, o.rd_valid},
               {"rd_data_o", any ? d.rd_data_o : 0, any ? static_cast<std::int64_t>(o.rd_data) : 0},
               {"rd_gap_o", any ? d.rd_gap_o : 0, any ? o.rd_gap : 0},
               {"full_o", d.full_o, o.full},
               {"count_o", d.count_o, o.count},
               {"overrun_o", d.overrun_o, o.overrun},
               {"overrun_count_o", d.overrun_count_o, o.overrun_count}});
    sb_.cover("full", o.full);
    sb_.cover("overrun", o.overrun_count != before.overrun_count);
    sb_.cover("write_full_with_read", before.full && in.wr_valid && in.rd_ready);
    sb_.cover("overrun_while_clearing", in.clear_overrun && o.overrun_count != before.overrun_count);
    sb_.cover("gap", o.rd_valid && o.rd_gap);
    sb_.cover("empty_read", !before.rd_valid && in.rd_ready);
  }

  const FifoOutput& out() const { return model_.output(); }
  nf::tb::Rng& rng() { return rng_; }
  nf::tb::Scoreboard& sb() { return sb_; }
  std::uint64_t cycles() const { return tb_.cycle(); }
  int finish() {
    std::cout << "tb_fifo: " << tb_.cycle() << " cycles, " << static_cast<std::uint64_t>(tb_.cycles_per_second())
              << " cycles/s\n";
    return sb_.verdict(std::cout);
  }

 private:
  static std::string describe(const FifoInput& in) {
    std::ostringstream os;
    os << "wr_valid_i " << in.wr_valid << " wr_data_i 0x" << std::hex << in.wr_data << std::dec << " rd_ready_i "
       << in.rd_ready << " clear_overrun_i " << in.clear_overrun;
    return os.str();
  }

  nf::tb::Testbench<Vnf_fifo> tb_;
  nf::tb::Scoreboard sb_;
  nf::tb::Rng rng_;
  Fifo model_;
};

void directed(FifoBench& b) {
  const std::uint64_t frame_err = 1u << 8, parity_err = 1u << 9, brk = 1u << 10, noise = 1u << 11;
  const std::uint64_t flags[] = {frame_err, parity_err, brk | frame_err, noise, parity_err | frame_err};
  // Fill with flagged words: no overrun at any point.
  for (unsigned i = 0; i < (1u << kDepthLog2); ++i) b.cycle(FifoInput{true, (i + 1) | flags[i % 5], false, false});
  b.sb().check(b.cycles(), 0, [] { return "FIFO filled by words with error flags"; },
               {{"directed.full", b.out().full, 1},
                {"directed.overrun", b.out().overrun, 0},
                {"directed.overrun_count", b.out().overrun_count, 0}});
  // A flagged word into the full FIFO in the clock of a read: stored, no overrun.
  b.cycle(FifoInput{true, 0x99 | parity_err, true, false});
  b.sb().check(b.cycles(), 0, [] { return "write into a full FIFO with a read"; },
               {{"directed.overrun", b.out().overrun, 0}, {"directed.count", b.out().count, 1u << kDepthLog2}});
  // No room: one overrun, in the clock of clear_overrun_i: the flag stays set.
  b.cycle(FifoInput{true, 0xAA | frame_err, false, true});
  b.sb().check(b.cycles(), 0, [] { return "overrun while clearing"; },
               {{"directed.overrun", b.out().overrun, 1}, {"directed.overrun_count", b.out().overrun_count, 1}});
  while (b.out().rd_valid) b.cycle(FifoInput{false, 0, true, false});
  b.cycle(FifoInput{true, 0x55, false, true});
  b.cycle(FifoInput{});  // readable from the second clock after the write
  b.sb().check(b.cycles(), 0, [] { return "the word after the loss"; },
               {{"directed.rd_valid", b.out().rd_valid, 1},
                {"directed.gap", b.out().rd_gap, 1},
                {"directed.overrun", b.out().overrun, 0}});
  b.cycle(FifoInput{false, 0, true, false});
}

}  // namespace

int main(int argc, char** argv) {
  const nf::tb::Options opt = nf::tb::parse_options(argc, argv, "tb_fifo");
  FifoBench b(opt, argc, argv);
  directed(b);
  const std::uint64_t clocks = opt.samples != 0 ? opt.samples : 2'000'000;
  auto& rng = b.rng();
  for (std::uint64_t c = 0; c < clocks;) {
    const double pw = rng.uniform(), pr = rng.uniform() * rng.uniform();
    const std::uint64_t len = static_cast<std::uint64_t>(rng.range(10, 2000));
    for (std::uint64_t i = 0; i < len; ++i, ++c) {
      b.cycle(FifoInput{rng.chance(pw), rng.next() & 0xFFFu, rng.chance(pr), rng.chance(0.002)});
    }
  }
  return b.finish();
}
