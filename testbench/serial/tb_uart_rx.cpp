// Verilator testbench of nf_uart_rx: the RTL against the cycle model nf::ref::serial::UartRx,
// every output compared on every clock cycle; and the model against what the sender put on the
// line (sim/uart_line.hpp) wherever the line is clean enough for that to be a certainty.
//
// Directed cases (the field failure modes of UART receivers and the contract's corners): every
// byte in every format; a sender 3 % fast or slow sending back to back with one stop bit (a
// receiver that waits for the end of the stop bit loses bytes unless the sender sends two); two
// stop bits each checked; bit counters restarted by every start bit (after a false start, a
// framing error, a break); sampling in the middle of the bit (each bit right only in its middle
// third); single-sample glitches at every sixteenth of every bit; parity and framing errors; breaks;
// random glitches and bit errors (BER 1e-3) on a long stream.
// Randomised part: --samples N bytes (default 700000) in segments of random rate (mostly 2 Mbaud
// and 921600, some 115200, 9600 and faster-than-real ratios), rate error (+-3 %), format, gaps,
// errors, breaks, random glitches and bit errors (BER 1e-3), from the seed (NF_SEED or --seed).
//
//   tb_uart_rx [--seed N] [--samples N] [--trace FILE.fst [--trace-from CYCLE]] [--quiet]

#include <Vnf_uart_rx.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <deque>
#include <iostream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "refmodel/serial/baud_gen.hpp"
#include "refmodel/serial/uart_rx.hpp"
#include "sim/uart_line.hpp"
#include "testbench/common/options.hpp"
#include "testbench/common/rng.hpp"
#include "testbench/common/scoreboard.hpp"
#include "testbench/common/testbench.hpp"

namespace {

using nf::ref::serial::UartConfig;
using nf::ref::serial::UartRx;
using nf::ref::serial::UartRxOutput;
using nf::sim::UartChar;
using nf::sim::UartLine;
using nf::sim::UartLineConfig;

constexpr double kClock = 100e6;

struct Segment {
  double baud = 921600;
  double rate_error = 0;
  UartConfig cfg;
  int sender_stop_bits = 1;
  bool truth = true;  // the decoded bytes must equal the sent ones
  std::string name;
};

class RxBench {
 public:
  RxBench(const nf::tb::Options& opt, int argc, char** argv)
      : opt_(opt), tb_(opt, argc, argv), sb_("nf_uart_rx", opt.inject_mismatch), rng_(opt.seed) {
    for (const char* p : {"baud_9600",      "baud_115200",    "baud_921600", "baud_2M",    "baud_fast_ratio",
                          "rate_fast_3pct", "rate_slow_3pct", "parity_even", "parity_odd", "stop2",
                          "false_start",    "frame_err",      "parity_err",  "break",      "noise",
                          "wait_high",      "back_to_back",   "glitches",    "bit_errors", "truth_byte"}) {
      sb_.declare(p);
    }
    tb_.reset();
    model_.reset();
  }

  // One clock with the line at `rxd`.
  void cycle(bool rxd) {
    auto& d = tb_.dut();
    const auto time = static_cast<std::uint32_t>(tb_.cycle());
    d.rxd_i = rxd;
    d.cfg_baud_inc_i = cfg_.baud_inc;
    d.cfg_parity_i = cfg_.parity;
    d.cfg_stop2_i = cfg_.stop2;
    d.time_i = time;
    tb_.tick();
    const UartRxOutput& o = model_.tick(rxd, time, cfg_);
    const std::uint64_t cyc = tb_.cycle() - 1;
    sb_.check(cyc, bytes_, [&] { return describe(rxd, time); },
              {{"m_valid_o", d.m_valid_o, o.valid},
               {"m_data_o", d.m_data_o, o.data},
               {"m_frame_err_o", d.m_frame_err_o, o.frame_err},
               {"m_parity_err_o", d.m_parity_err_o, o.parity_err},
               {"m_break_o", d.m_break_o, o.brk},
               {"m_noise_o", d.m_noise_o, o.noise},
               {"m_time_o", d.m_time_o, o.time}});
    const bool idle_before = state_ == UartRx::State::Idle;
    if (idle_before && model_.state() == UartRx::State::Receive) ++starts_;
    if (state_ == UartRx::State::Receive && model_.state() == UartRx::State::Idle && !o.valid) sb_.cover("false_start");
    if (model_.state() == UartRx::State::WaitHigh) sb_.cover("wait_high");
    state_ = model_.state();
    if (o.valid) {
      ++bytes_;
      sb_.cover("frame_err", o.frame_err && !o.brk);
      sb_.cover("parity_err", o.parity_err);
      sb_.cover("break", o.brk);
      sb_.cover("noise", o.noise);
      if (last_valid_cycle_ != 0 && cyc - last_valid_cycle_ < static_cast<std::uint64_t>(10.6 * kClock / seg_.baud)) {
        sb_.cover("back_to_back");
      }
      last_valid_cycle_ = cyc;
      got_.push_back(o);
    }
  }

  // Runs the line until what is queued has gone out and `tail_bits` more; then checks the
  // received bytes against the sent ones if the segment says so.
  void run(UartLine& line, double tail_bits = 3.0) {
    const double end = line.queued_until() + tail_bits * line.bit_clocks();
    while (static_cast<double>(line.clock()) < end) cycle(line.next());
    // A random glitch in the tail may have started a character: let it end on a quiet line, or it
    // would end under the next segment's configuration and count there.
    while (model_.state() != UartRx::State::Idle) cycle(true);
    settle(line);
  }

  void begin(const Segment& s) {
    seg_ = s;
    cfg_ = s.cfg;
    got_.clear();
    sb_.cover("baud_9600", s.baud == 9600);
    sb_.cover("baud_115200", s.baud == 115200);
    sb_.cover("baud_921600", s.baud == 921600);
    sb_.cover("baud_2M", s.baud == 2e6);
    sb_.cover("baud_fast_ratio", s.baud > 3e6);
    sb_.cover("rate_fast_3pct", s.rate_error >= 0.029);
    sb_.cover("rate_slow_3pct", s.rate_error <= -0.029);
    sb_.cover("parity_even", s.cfg.parity == 1);
    sb_.cover("parity_odd", s.cfg.parity == 2);
    sb_.cover("stop2", s.cfg.stop2);
  }

  UartLineConfig line_config(const Segment& s) {
    UartLineConfig l;
    l.clock_hz = kClock;
    l.baud = s.baud;
    l.rate_error = s.rate_error;
    l.parity = nf::ref::serial::parity_enabled(s.cfg.parity) ? s.cfg.parity : 0;
    l.stop_bits = s.sender_stop_bits;
    l.start_clock = 10.0 + rng_.uniform() * 50.0;  // the line's own clock starts at 0
    return l;
  }

  nf::tb::Rng& rng() { return rng_; }
  nf::tb::Scoreboard& sb() { return sb_; }
  std::uint64_t bytes() const { return bytes_; }
  const nf::tb::Options& options() const { return opt_; }

  int finish() {
    std::cout << "tb_uart_rx: " << tb_.cycle() << " cycles, " << bytes_ << " bytes received (" << truth_bytes_
              << " checked against the line), " << starts_ << " start bits, "
              << static_cast<std::uint64_t>(tb_.cycles_per_second()) << " cycles/s\n";
    return sb_.verdict(std::cout);
  }

 private:
  void settle(UartLine& line) {
    auto& sent = line.sent();
    if (seg_.truth) {
      sb_.check(tb_.cycle(), truth_bytes_, [&] { return "segment " + seg_.name + ": bytes received vs sent"; },
                {{"truth.count", static_cast<std::int64_t>(got_.size()), static_cast<std::int64_t>(sent.size())}});
      const bool odd = nf::ref::serial::parity_odd(seg_.cfg.parity);
      for (std::size_t i = 0; i < got_.size() && i < sent.size(); ++i) {
        const auto& s = sent[i];
        const auto& g = got_[i];
        sb_.check(tb_.cycle(), truth_bytes_, [&] { return "segment " + seg_.name + ": byte vs the line"; },
                  {{"truth.data", g.data, s.is_break ? 0 : s.data},
                   {"truth.frame_err", g.frame_err, s.bad_stop || s.is_break},
                   {"truth.parity_err", g.parity_err, s.is_break ? odd : s.bad_parity},
                   {"truth.break", g.brk, s.is_break}});
        sb_.cover("truth_byte");
        ++truth_bytes_;
      }
    }
    sent.clear();
    got_.clear();
  }

  std::string describe(bool rxd, std::uint32_t time) const {
    std::ostringstream os;
    os << "segment " << seg_.name << " rxd_i " << rxd << " time_i " << time << " | cfg inc " << cfg_.baud_inc
       << " parity " << int(cfg_.parity) << " stop2 " << cfg_.stop2 << " | model state "
       << static_cast<int>(model_.state());
    return os.str();
  }

  nf::tb::Options opt_;
  nf::tb::Testbench<Vnf_uart_rx> tb_;
  nf::tb::Scoreboard sb_;
  nf::tb::Rng rng_;
  UartRx model_;
  UartConfig cfg_;
  Segment seg_;
  UartRx::State state_ = UartRx::State::Idle;
  std::vector<UartRxOutput> got_;
  std::uint64_t bytes_ = 0, truth_bytes_ = 0, starts_ = 0, last_valid_cycle_ = 0;
};

Segment segment(double baud, double rate_error, std::uint8_t parity, bool stop2, int sender_stops, std::string name) {
  Segment s;
  s.baud = baud;
  s.rate_error = rate_error;
  s.cfg = UartConfig{nf::ref::serial::baud_increment(baud, kClock), parity, stop2};
  s.sender_stop_bits = sender_stops;
  s.name = std::move(name);
  return s;
}

void every_byte_every_format(RxBench& b) {
  for (std::uint8_t parity : {0, 1, 2, 3}) {
    for (bool stop2 : {false, true}) {
      const Segment s = segment(2e6, 0, parity, stop2, stop2 ? 2 : 1, "every_byte_p" + std::to_string(parity));
      b.begin(s);
      UartLine line(b.line_config(s), b.rng().next());
      for (int v = 0; v < 256; ++v) line.send(static_cast<std::uint8_t>(v));
      b.run(line);
    }
  }
}

// A sender 3 % fast or slow, back to back, at the project's rates (the FOG's 921600, the
// inclinometer's and the host's 115200, the GPS's 9600), with one stop bit; then two.
void rate_errors_back_to_back(RxBench& b) {
  for (double baud : {921600.0, 115200.0, 9600.0, 2e6, 100e6 / 16 / 1.3}) {  // the last: 1.3 clocks a tick
    for (double err : {0.03, -0.03}) {
      for (bool stop2 : {false, true}) {
        const Segment s = segment(baud, err, 0, stop2, stop2 ? 2 : 1, "rate_" + std::to_string(err));
        b.begin(s);
        UartLine line(b.line_config(s), b.rng().next());
        const int n = baud < 1e4 ? 4 : baud < 2e5 ? 30 : 300;
        for (int i = 0; i < n; ++i) line.send(static_cast<std::uint8_t>(b.rng().next()));
        b.run(line);
      }
    }
  }
}

// Every start bit restarts the bit counters: a false start right before a byte, a framing error,
// a break, each followed by a byte that must come out intact.
void counters_restart(RxBench& b) {
  const Segment s = segment(921600, 0.01, 1, false, 1, "restart");
  b.begin(s);
  UartLine line(b.line_config(s), b.rng().next());
  const double bit = line.bit_clocks();
  for (int rep = 0; rep < 20; ++rep) {
    line.send(UartChar{static_cast<std::uint8_t>(0x3C + rep), 0, false, true});  // framing error
    UartChar after{static_cast<std::uint8_t>(0xC3 - rep)};
    after.idle_bits_before = 1.0;
    line.send(after);
    line.line_break(12 + rep);
    UartChar after_break{static_cast<std::uint8_t>(0x5A + rep)};
    after_break.idle_bits_before = 1.5;
    line.send(after_break);
  }
  b.run(line);
  // False starts: single glitches low in the idle line, half a bit or more before a start bit.
  const Segment g = segment(921600, 0, 0, false, 1, "false_start");
  b.begin(g);
  UartLine line2(b.line_config(g), b.rng().next());
  for (int rep = 0; rep < 40; ++rep) {
    UartChar c{static_cast<std::uint8_t>(b.rng().next())};
    c.idle_bits_before = 2.0;
    line2.send(c);
  }
  // Glitches placed 1.6 bits before each start edge (the false start is over 0.5 bit later).
  std::deque<double> starts;
  for (const auto& sc : line2.sent()) starts.push_back(sc.start_clock);
  const double end = line2.queued_until() + 3 * bit;
  while (static_cast<double>(line2.clock()) < end) {
    const double t = static_cast<double>(line2.clock());
    bool level = line2.next();
    while (!starts.empty() && t > starts.front()) starts.pop_front();
    if (!starts.empty() && t >= starts.front() - 1.6 * bit && t < starts.front() - 1.6 * bit + 3) level = false;
    b.cycle(level);
  }
  b.run(line2);
}

// Each data bit right only in its middle third: the opposite level in its first and last thirds.
void mid_bit_sampling(RxBench& b) {
  for (double baud : {115200.0, 921600.0, 2e6}) {
    const Segment s = segment(baud, 0, 0, false, 1, "mid_bit");
    b.begin(s);
    const double bit = kClock / baud;
    UartLine line(b.line_config(s), b.rng().next());  // only for the bookkeeping of what was sent
    std::vector<std::uint8_t> bytes;
    for (int i = 0; i < 64; ++i) bytes.push_back(static_cast<std::uint8_t>(b.rng().next()));
    const double char_clocks = 11 * bit;
    for (auto v : bytes) line.send(UartChar{v, 1.0});
    const double t0 = line.sent().front().start_clock;
    const double end = line.queued_until() + 3 * bit;
    for (std::uint64_t c = line.clock(); static_cast<double>(c) < end; ++c) {
      line.next();
      bool level = true;
      const double t = static_cast<double>(c) - t0 + bit;  // the idle bit before each character
      if (t >= 0) {
        const auto ch = static_cast<std::size_t>(t / char_clocks);
        const double in_char = t - static_cast<double>(ch) * char_clocks - bit;
        if (ch < bytes.size() && in_char >= 0) {
          const int k = static_cast<int>(in_char / bit);
          const double frac = in_char / bit - k;
          if (k < 10) {
            level = k == 0 ? false : k == 9 ? true : ((bytes[ch] >> (k - 1)) & 1u) != 0;
            if (k >= 1 && k <= 8 && (frac < 1.0 / 3 || frac >= 2.0 / 3)) level = !level;
          }
        }
      }
      b.cycle(level);
    }
    b.run(line, 0);
  }
}

// A glitch (shorter than a tick: it can reach one sample at most) at every sixteenth of every bit
// up to the middle of the stop bit.
void single_sample_glitches(RxBench& b) {
  for (double baud : {921600.0, 2e6}) {
    const Segment s = segment(baud, 0.01, 2, false, 1, "glitch_every_position");
    b.begin(s);
    UartLine line(b.line_config(s), b.rng().next());
    const double tick = (1 << 24) / static_cast<double>(s.cfg.baud_inc);
    for (int pos = 0; pos < 11 * 16; ++pos) {
      UartChar c{static_cast<std::uint8_t>(b.rng().next())};
      c.idle_bits_before = 1.5;
      c.glitch_at = pos / 16.0 + 0.02;
      c.glitch_clocks = static_cast<unsigned>(std::floor(tick));
      if (c.glitch_at < 10.5) line.send(c);  // 11 bits with the odd parity bit: stop middle at 10.5
    }
    b.run(line);
  }
}

void errors_and_breaks(RxBench& b) {
  for (std::uint8_t parity : {1, 2}) {
    for (bool stop2 : {false, true}) {
      const Segment s = segment(921600, 0, parity, stop2, stop2 ? 2 : 1, "errors");
      b.begin(s);
      UartLine line(b.line_config(s), b.rng().next());
      for (int i = 0; i < 60; ++i) {
        const auto v = static_cast<std::uint8_t>(b.rng().next());
        switch (i % 5) {
          case 0: line.send(UartChar{v, 0, true, false}); break;
          case 1:
            line.send(UartChar{static_cast<std::uint8_t>(v | 1u), 0, false, true});
            line.idle(1);
            break;  // 0 would be a break
          case 2:
            line.line_break(13 + static_cast<double>(b.rng().range(0, 30)));
            line.idle(1);
            break;  // longer than a character
          default: line.send(v); break;
        }
      }
      b.run(line);
    }
  }
}

// Random glitches (up to a tick and a half: some reach two samples) and bit errors at 1e-3 on a
// long stream: no certainty about the bytes, the RTL must still be the model.
void impairments(RxBench& b) {
  for (int kind = 0; kind < 2; ++kind) {
    Segment s = segment(kind == 0 ? 921600 : 2e6, 0.01, 1, false, 1, kind == 0 ? "random_glitches" : "ber_1e-3");
    s.truth = false;
    UartLine line(b.line_config(s), b.rng().next());
    if (kind == 0) {
      line.set_glitches(1.0 / 3000, static_cast<unsigned>(1.5 * 100e6 / 16 / s.baud));
      b.sb().cover("glitches");
    } else {
      line.set_bit_error_rate(1e-3);
      b.sb().cover("bit_errors");
    }
    b.begin(s);
    for (int i = 0; i < 3000; ++i) line.send(static_cast<std::uint8_t>(b.rng().next()));
    b.run(line);
  }
}

void randomised(RxBench& b, std::uint64_t bytes) {
  auto& rng = b.rng();
  std::uint64_t sent = 0;
  int n_seg = 0;
  while (sent < bytes) {
    const double r = rng.uniform();
    double baud;
    std::uint64_t n;
    if (r < 0.45) {
      baud = 2e6, n = static_cast<std::uint64_t>(rng.range(200, 3000));
    } else if (r < 0.80) {
      baud = 921600, n = static_cast<std::uint64_t>(rng.range(200, 2000));
    } else if (r < 0.90) {
      baud = 100e6 / 16 / (1.02 + 0.5 * rng.uniform()), n = static_cast<std::uint64_t>(rng.range(500, 5000));
    } else if (r < 0.97) {
      baud = rng.chance(0.5) ? 460800 : 230400, n = static_cast<std::uint64_t>(rng.range(50, 300));
    } else if (r < 0.995) {
      baud = 115200, n = static_cast<std::uint64_t>(rng.range(10, 60));
    } else {
      baud = 9600, n = static_cast<std::uint64_t>(rng.range(2, 5));
    }
    const double err = rng.chance(0.1) ? 0.0 : (rng.uniform() * 2 - 1) * 0.03;
    const auto parity = static_cast<std::uint8_t>(rng.range(0, 3));
    const bool stop2 = rng.chance(0.3);
    const int sender_stops = stop2 ? 2 : (rng.chance(0.2) ? 2 : 1);
    Segment s = segment(baud, err, parity, stop2, sender_stops, "random#" + std::to_string(n_seg++));
    UartLine line(b.line_config(s), rng.next());
    const int kind = static_cast<int>(rng.range(0, 9));
    const bool gaps = rng.chance(0.5);
    const double tick = (1 << 24) / static_cast<double>(s.cfg.baud_inc);
    if (kind == 7) {  // random glitches, up to one and a half ticks long: no certainty on the bytes
      line.set_glitches(1.0 / (rng.uniform() * 2000 + 200),
                        static_cast<unsigned>(std::max(1.0, std::floor(tick * 1.5))));
      s.truth = false;
      b.sb().cover("glitches");
    } else if (kind == 8) {
      line.set_bit_error_rate(1e-3);
      s.truth = false;
      b.sb().cover("bit_errors");
    }
    s.name += " (" + std::to_string(baud) + " Bd, rate error " + std::to_string(err) + ", parity " +
              std::to_string(parity) + ", stop2 " + std::to_string(stop2) + ", sender stops " +
              std::to_string(sender_stops) + ", kind " + std::to_string(kind) + ", gaps " + std::to_string(gaps) + ")";
    b.begin(s);
    std::uint64_t i = 0;
    auto top_up = [&] {
      while (line.queued_until() < static_cast<double>(line.clock()) + 40 * line.bit_clocks() && i < n) {
        const auto v = static_cast<std::uint8_t>(rng.next());
        UartChar c{v};
        c.idle_bits_before = gaps && rng.chance(0.3) ? rng.uniform() * 3 : 0.0;
        if (kind == 6) {  // flags and breaks, each followed by an idle bit (so the truth holds)
          const int e = static_cast<int>(rng.range(0, 7));
          if (e == 0 && nf::ref::serial::parity_enabled(parity)) c.bad_parity = true;
          if (e == 1) c.bad_stop = true;
          if (e == 2) {
            line.line_break(nf::ref::serial::char_bits(s.cfg) + 1 + rng.uniform() * 20);
            line.idle(1);
          }
          if (c.bad_stop) {
            c.stop_bits = 1;
            c.data |= 1u;  // data 0 with a low stop bit is a break on the line
          }
        }
        if (kind == 5 && rng.chance(0.3)) {  // placed single-sample glitches, before the last stop bit
          // (one after the last stop bit's samples is a false start that a 3 % slow sender's next
          // start bit may run into: single_sample_glitches() covers the stop bit at 1 %)
          c.glitch_at = rng.uniform() * (nf::ref::serial::char_bits(s.cfg) - 1.0);
          c.glitch_clocks = static_cast<unsigned>(std::floor(tick));
          c.idle_bits_before = std::max(c.idle_bits_before, 1.0);
        }
        line.send(c);
        if (c.bad_stop) line.idle(1);
        ++i;
      }
    };
    top_up();
    while (i < n || static_cast<double>(line.clock()) < line.queued_until() + 3 * line.bit_clocks()) {
      b.cycle(line.next());
      if ((line.clock() & 255) == 0) top_up();
    }
    b.run(line, 2 * nf::ref::serial::char_bits(s.cfg));
    sent += n;
  }
}

}  // namespace

int main(int argc, char** argv) {
  const nf::tb::Options opt = nf::tb::parse_options(argc, argv, "tb_uart_rx");
  RxBench b(opt, argc, argv);
  every_byte_every_format(b);
  rate_errors_back_to_back(b);
  counters_restart(b);
  mid_bit_sampling(b);
  single_sample_glitches(b);
  errors_and_breaks(b);
  impairments(b);
  const std::uint64_t directed = b.bytes();
  randomised(b, opt.samples != 0 ? opt.samples : 700'000);
  std::cout << "tb_uart_rx: " << directed << " bytes in the directed cases, " << b.bytes() - directed
            << " in the randomised part\n";
  return b.finish();
}
