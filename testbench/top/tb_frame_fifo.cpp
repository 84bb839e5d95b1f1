// Verilator testbench of nf_frame_fifo (Depth 64 words, TimeDepth 8 frames, as nf_rx_port uses it):
// the RTL against the cycle model nf::ref::top::FrameFifo, every output on every clock cycle
// (rd_word_o, frame_time_o, count_o, overflow_o, drop_count_o, frame_done_o). On top of that, a
// transaction check: every word popped is the next word the sender sent of a kept frame (frames in
// order, kept whole, first/last in place, none duplicated), and the read that pops a first word
// puts that frame's own start time on frame_time_o.
// Directed first: a word lost in the data FIFO (a 70-word frame with cfg_frame_len_i 64), then one
// clear_overflow_i clock must clear overflow_o (the RTL used to need two: it followed nf_fifo's own
// sticky overrun flag one clock late, which the same clear resets only at that edge); then 65546
// one-word frames with nothing read: all but 8 dropped, drop_count_o wraps past 65535.
// The random phases include cfg_frame_len_i = 0 (frames of 1..80 words come anyway): the
// first word itself must fit, or the frame is dropped (the RTL used to keep the frame, lose its
// first word on a full FIFO and queue its time: every later frame_time was the previous frame's).
// Stimulus: --samples N clocks (default 4*10^6, about 1.5 s) in phases of random settings: frame
// length 1..64 (short ones fill the 8-entry time FIFO, long ones the 64 words), gaps between
// frames 0..200 clocks, read probability 0..1 (stalls to full speed, reads of an empty FIFO), frames of another
// length than cfg_frame_len_i (a profile change: words lost in the data FIFO), clear_overflow_i at
// random times, and a reset now and then (mid-frame included).
//
//   tb_frame_fifo [--seed N] [--samples N] [--trace FILE.fst [--trace-from CYCLE]] [--quiet]

#include <Vnf_frame_fifo.h>

#include <cstdint>
#include <deque>
#include <iostream>
#include <sstream>
#include <string>

#include "dsp/hal/registers.hpp"
#include "refmodel/top/frame_fifo.hpp"
#include "testbench/common/options.hpp"
#include "testbench/common/rng.hpp"
#include "testbench/common/scoreboard.hpp"
#include "testbench/common/testbench.hpp"

namespace {

using nf::ref::top::FrameFifo;
using nf::ref::top::FrameFifoInput;
using nf::ref::top::FrameFifoOutput;

struct SentWord {
  std::uint16_t word;  // {last, first, data}
  std::uint32_t time;  // the frame's start time
};

class FrameFifoBench {
 public:
  FrameFifoBench(const nf::tb::Options& opt, int argc, char** argv)
      : tb_(opt, argc, argv), sb_("nf_frame_fifo", opt.inject_mismatch), rng_(opt.seed) {
    for (const char* p : {"frame_kept", "drop_data_full", "drop_time_full", "word_lost", "loss_while_clearing",
                          "overflow_cleared", "fifo_full", "pop_first", "pop_empty", "pop_with_push", "frame_done",
                          "frame_len_0", "drop_len_0_full", "frame_len_1", "frame_len_64", "reset_mid_frame"}) {
      sb_.declare(p);
    }
    reset();
  }

  void reset() {
    auto& d = tb_.dut();
    d.s_valid_i = 0;
    d.rd_i = 0;
    d.clear_overflow_i = 0;
    tb_.reset();
    model_.reset();
    expect_.clear();
    frame_kept_ = false;
  }

  void cycle(const FrameFifoInput& in) {
    auto& d = tb_.dut();
    d.s_valid_i = in.s_valid;
    d.s_data_i = in.s_data;
    d.s_first_i = in.s_first;
    d.s_last_i = in.s_last;
    d.s_time_i = in.s_time;
    d.cfg_frame_len_i = in.cfg_frame_len;
    d.rd_i = in.rd;
    d.clear_overflow_i = in.clear_overflow;
    const FrameFifoOutput before = model_.output();
    const std::uint32_t time_count = model_.time_count();
    const std::uint64_t cyc = tb_.cycle();
    tb_.tick();
    const FrameFifoOutput& o = model_.tick(in);
    const auto inputs = [&] { return describe(in); };
    sb_.check(cyc, index_, inputs,
              {{"rd_word_o", d.rd_word_o, o.rd_word},
               {"frame_time_o", d.frame_time_o, o.frame_time},
               {"count_o", d.count_o, o.count},
               {"overflow_o", d.overflow_o, o.overflow},
               {"drop_count_o", d.drop_count_o, o.drop_count},
               {"frame_done_o", d.frame_done_o, o.frame_done}});

    // The transaction view: what was popped against what was sent.
    // rd_word_o is laid out as the frame_data register (rtl/top/regmap.json) that it feeds.
    namespace fd = nf::dsp::hal::reg::uart::frame_data;
    const bool pop = in.rd && (before.rd_word & fd::kValid) != 0;
    if (pop) {
      const auto got = static_cast<std::uint16_t>(before.rd_word & (fd::kLast | fd::kFirst | fd::kDataMask));
      const SentWord want = expect_.empty() ? SentWord{0xFFFF, 0} : expect_.front();
      if (!expect_.empty()) expect_.pop_front();
      const bool first = (got & fd::kFirst) != 0;
      sb_.check(cyc, index_, inputs,
                {{"popped_word", got, want.word},
                 {"frame_time_after_first", first ? d.frame_time_o : 0, first ? want.time : 0}});
      sb_.cover("pop_first", first);
      sb_.cover("pop_with_push", in.s_valid);
    }
    sb_.cover("pop_empty", in.rd && !pop);
    if (in.s_valid) {
      if (in.s_first) {
        frame_kept_ = o.drop_count == before.drop_count;
        frame_time_ = in.s_time;
        sb_.cover("frame_kept", frame_kept_);
        sb_.cover("drop_data_full", !frame_kept_ && time_count < 8);
        sb_.cover("drop_time_full", !frame_kept_ && time_count == 8);
        sb_.cover("drop_len_0_full", !frame_kept_ && in.cfg_frame_len == 0 && before.count == model_.depth());
      }
      if (frame_kept_ && !model_.word_lost()) {
        const auto word = static_cast<std::uint16_t>((in.s_last << 9) | (in.s_first << 8) | in.s_data);
        expect_.push_back(SentWord{word, frame_time_});
      }
    }
    sb_.cover("word_lost", model_.word_lost());
    sb_.cover("loss_while_clearing", model_.word_lost() && in.clear_overflow);
    sb_.cover("overflow_cleared", before.overflow && !o.overflow);
    sb_.cover("fifo_full", o.count == model_.depth());
    sb_.cover("frame_done", o.frame_done);
  }

  const FrameFifoOutput& out() const { return model_.output(); }
  bool dut_overflow() const { return tb_.dut().overflow_o != 0; }
  nf::tb::Rng& rng() { return rng_; }
  nf::tb::Scoreboard& sb() { return sb_; }
  std::uint64_t cycles() const { return tb_.cycle(); }
  void next_index() { ++index_; }
  int finish() {
    std::cout << "tb_frame_fifo: " << tb_.cycle() << " cycles, " << static_cast<std::uint64_t>(tb_.cycles_per_second())
              << " cycles/s\n";
    return sb_.verdict(std::cout);
  }

 private:
  static std::string describe(const FrameFifoInput& in) {
    std::ostringstream os;
    os << "s_valid_i " << in.s_valid << " s_data_i 0x" << std::hex << unsigned{in.s_data} << std::dec << " s_first_i "
       << in.s_first << " s_last_i " << in.s_last << " s_time_i " << in.s_time << " cfg_frame_len_i "
       << unsigned{in.cfg_frame_len} << " rd_i " << in.rd << " clear_overflow_i " << in.clear_overflow;
    return os.str();
  }

  nf::tb::Testbench<Vnf_frame_fifo> tb_;
  nf::tb::Scoreboard sb_;
  nf::tb::Rng rng_;
  FrameFifo model_;
  std::deque<SentWord> expect_;
  bool frame_kept_ = false;
  std::uint32_t frame_time_ = 0;
  std::uint64_t index_ = 0;  // the frame being sent
};

void directed(FrameFifoBench& b) {
  for (int i = 0; i < 70; ++i) b.cycle(FrameFifoInput{true, static_cast<std::uint8_t>(i), i == 0, i == 69, 7, 64});
  b.cycle(FrameFifoInput{});
  const bool set = b.out().overflow;
  b.cycle(FrameFifoInput{false, 0, false, false, 0, 64, false, true});
  for (int i = 0; i < 4; ++i) b.cycle(FrameFifoInput{false, 0, false, false, 0, 64});
  b.sb().check(b.cycles(), 0, [] { return "70 words in, one clear_overflow_i clock, 4 idle clocks"; },
               {{"directed.overflow_was_set", set, 1}, {"directed.overflow_after_one_clear", b.dut_overflow(), 0}});
  b.reset();
}

// The drop count through all 16 bits and its wrap: nothing is read, 8 one-word frames fill the
// time FIFO, and each of the next 65538 frames is dropped at its first word, counted modulo 2^16
// (every output against the model every clock).
void drop_count_wraps(FrameFifoBench& b) {
  constexpr std::uint32_t kFrames = 8 + 65536 + 2;
  for (std::uint32_t i = 0; i < kFrames; ++i) {
    b.cycle(FrameFifoInput{true, static_cast<std::uint8_t>(i), true, true, i, 1});
  }
  b.sb().check(b.cycles(), 0, [] { return "8 frames kept, 65538 dropped"; },
               {{"directed.drop_count_wrapped", b.out().drop_count, 2}});
  b.reset();
}

}  // namespace

int main(int argc, char** argv) {
  const nf::tb::Options opt = nf::tb::parse_options(argc, argv, "tb_frame_fifo");
  FrameFifoBench b(opt, argc, argv);
  directed(b);
  drop_count_wraps(b);
  auto& rng = b.rng();
  const std::uint64_t clocks = opt.samples != 0 ? opt.samples : 4'000'000;
  while (b.cycles() < clocks) {
    // One phase: its settings, then frames until the phase's clocks are spent.
    const int kind = static_cast<int>(rng.range(0, 3));
    const auto len = static_cast<std::uint8_t>(kind == 0   ? rng.range(0, 8)
                                               : kind == 1 ? (rng.chance(0.2) ? 64 : rng.range(40, 64))
                                                           : rng.range(1, 64));
    const std::int64_t max_gap = rng.chance(0.5) ? 3 : 200;
    const double p_read = rng.chance(0.2) ? 0.0 : rng.chance(0.3) ? 1.0 : rng.uniform();
    const double p_other_len = rng.chance(0.3) ? 0.2 : 0.0;
    const double p_clear = rng.chance(0.5) ? (rng.chance(0.5) ? 0.01 : 0.1) : 0.0;
    const std::uint64_t end = b.cycles() + static_cast<std::uint64_t>(rng.range(200, 20000));
    b.sb().cover("frame_len_0", len == 0);
    b.sb().cover("frame_len_1", len == 1);
    b.sb().cover("frame_len_64", len == 64);
    while (b.cycles() < end) {
      std::int64_t n = len;
      if (len == 0 || rng.chance(p_other_len)) n = rng.range(1, 80);
      const auto time = static_cast<std::uint32_t>(rng.next());
      const std::int64_t reset_at = rng.chance(0.0005) ? rng.range(0, n) : -1;
      for (std::int64_t i = 0; i < n; ++i) {
        if (i == reset_at) {
          b.sb().cover("reset_mid_frame", i > 0);
          b.reset();
          break;
        }
        b.cycle(FrameFifoInput{true, static_cast<std::uint8_t>(rng.next()), i == 0, i == n - 1, time, len,
                               rng.chance(p_read), rng.chance(p_clear)});
      }
      b.next_index();
      for (std::int64_t g = rng.range(0, max_gap); g > 0; --g) {
        b.cycle(FrameFifoInput{false, static_cast<std::uint8_t>(rng.next()), rng.chance(0.5), rng.chance(0.5),
                               static_cast<std::uint32_t>(rng.next()), len, rng.chance(p_read), rng.chance(p_clear)});
      }
    }
  }
  return b.finish();
}
