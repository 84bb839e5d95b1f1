// Verilator testbench of nf_serial_port (nf_uart_rx -> nf_fifo -> nf_frame_asm, the frame engine on
// one port): the RTL against
// the cycle model nf::ref::serial::SerialPort, every output compared on every clock cycle, from the
// line waveform (sim/uart_line.hpp) to frames and counters. Where the line is clean, the frames
// must also be those refmodel/serial/frame_scan.hpp finds in the bytes as sent, with the start-bit
// time of their first byte; in byte mode the bytes read must be the bytes sent, minus the ones the
// FIFO reported as overruns, with the gap bit exactly after each loss.
//
// Directed: FOG frames (sim's encoder) at 921600 back to back, inclinometer frames at 115200, a
// false header before a good frame, frames split by a noise burst, a profile whose checksum starts
// late with four sync bytes, a FIFO filled with bytes carrying parity and framing errors and breaks
// (no overrun until a byte finds no room: the field failure mode), BER 1e-3 on FOG frames and on a
// CRC-32 profile (no false frame may pass the CRC).
// Randomised: --samples N bytes (default 350000) in segments of random profile, rate (mostly
// 2 Mbaud and 921600), rate error, junk, corruption, glitches, bit errors, byte mode with a DSP
// that stalls. time_us_i starts 4096 us below 2^31, so every timestamp bit moves.
//
//   tb_serial_port [--seed N] [--samples N] [--trace FILE.fst [--trace-from CYCLE]] [--quiet]

#include <Vnf_serial_port.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <deque>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "refmodel/serial/baud_gen.hpp"
#include "refmodel/serial/frame_profile.hpp"
#include "refmodel/serial/frame_scan.hpp"
#include "refmodel/serial/serial_port.hpp"
#include "sim/sensor_frames.hpp"
#include "sim/uart_line.hpp"
#include "testbench/common/options.hpp"
#include "testbench/common/rng.hpp"
#include "testbench/common/scoreboard.hpp"
#include "testbench/common/testbench.hpp"

namespace {

using nf::ref::FrameProfile;
using nf::ref::serial::FrameAsmConfig;
using nf::ref::serial::ScanByte;
using nf::ref::serial::SerialPort;
using nf::ref::serial::SerialPortConfig;
using nf::ref::serial::SerialPortInput;
using nf::ref::serial::SerialPortOutput;
using nf::ref::serial::UartConfig;
using nf::sim::UartChar;
using nf::sim::UartLine;
using nf::sim::UartLineConfig;

constexpr double kClock = 100e6;
constexpr std::uint64_t kClocksPerUs = 100;
// time_us_i = kTimeBase + clock / 100: the count crosses 2^31 4096 us into the run (in the first
// directed segment), so every bit of the timestamps (line, FIFO, assembler, frame out) moves.
constexpr std::uint32_t kTimeBase = 0x8000'0000u - 4096u;

constexpr FrameProfile kCrc16Profile{"crc16", {0xA5, 0x5A, 0xC3, 0}, 3, 24, nf::ref::ChecksumKind::Crc16Ccitt, 3,
                                     921600};
constexpr FrameProfile kCrc32Profile{"crc32", {0x7E, 0x81, 0x7E, 0x42}, 4, 40, nf::ref::ChecksumKind::Crc32Mpeg2, 0,
                                     921600};
constexpr FrameProfile kSum256Profile{"sum256", {0x24, 0, 0, 0}, 1, 8, nf::ref::ChecksumKind::Sum256, 1, 921600};
constexpr FrameProfile kLongProfile{"long64", {0x5A, 0xA5, 0, 0}, 2, 64, nf::ref::ChecksumKind::Crc16Ccitt, 2, 921600};
// The checksum starting late (byte 60 of 63) and a fourth sync byte 0xBD (with the CRC-32
// profile's 0x42, every bit of cfg_sync_i[31:24]): the profile registers' bits the other profiles
// leave at 0, in a directed segment.
constexpr FrameProfile kLateSumProfile{
    "late_sum", {0x3C, 0xA5, 0x5A, 0xBD}, 4, 63, nf::ref::ChecksumKind::Crc16Ccitt, 60, 921600};
const FrameProfile* const kProfiles[] = {&nf::ref::kFogProfile, &nf::ref::kInclinometerProfile,
                                         &kCrc16Profile,        &kCrc32Profile,
                                         &kSum256Profile,       &kLongProfile};

struct Frame {
  std::vector<std::uint8_t> bytes;
  std::uint32_t time = 0;
};

// Line statistics of a segment (for the BER figures).
struct FrameStats {
  std::uint64_t sent = 0, received = 0, lost = 0, false_frames = 0;
};

class PortBench {
 public:
  PortBench(const nf::tb::Options& opt, int argc, char** argv)
      : opt_(opt), tb_(opt, argc, argv), sb_("nf_serial_port", opt.inject_mismatch), rng_(opt.seed) {
    for (const char* p : {"frame_mode",       "byte_mode",     "profile_fog",          "profile_inclinometer",
                          "profile_crc16",    "profile_crc32", "profile_sum256",       "profile_long64",
                          "profile_late_sum", "good_frame",    "checksum_error",       "skipped",
                          "line_error",       "overrun",       "fifo_full_no_overrun", "back_to_back_frames",
                          "glitches",         "bit_errors",    "truth_frames",         "truth_bytes",
                          "gap_mid_frame"}) {
      sb_.declare(p);
    }
    tb_.reset();
    model_.reset();
  }

  void configure(const SerialPortConfig& c) { cfg_ = c; }
  const SerialPortConfig& config() const { return cfg_; }

  // One clock.
  void cycle(bool rxd, bool byte_ready = false, bool clear_overrun = false) {
    auto& d = tb_.dut();
    const std::uint64_t cyc = tb_.cycle();
    SerialPortInput in;
    in.rxd = rxd;
    in.time_us = kTimeBase + static_cast<std::uint32_t>(cyc / kClocksPerUs);
    in.byte_ready = byte_ready;
    in.clear_overrun = clear_overrun;
    d.rxd_i = rxd;
    d.time_us_i = in.time_us;
    d.cfg_baud_inc_i = cfg_.uart.baud_inc;
    d.cfg_parity_i = cfg_.uart.parity;
    d.cfg_stop2_i = cfg_.uart.stop2;
    d.cfg_frame_en_i = cfg_.frame_en;
    d.cfg_sync_i = cfg_.frame.sync;
    d.cfg_sync_len_i = cfg_.frame.sync_len;
    d.cfg_frame_len_i = cfg_.frame.frame_len;
    d.cfg_checksum_i = cfg_.frame.checksum;
    d.cfg_checksum_from_i = cfg_.frame.checksum_from;
    d.clear_overrun_i = clear_overrun;
    d.m_byte_ready_i = byte_ready;
    const bool byte_taken = model_.output().byte_valid && byte_ready;
    const SerialPortOutput before = model_.output();
    tb_.tick();
    const SerialPortOutput& o = model_.tick(in, cfg_);
    const bool any = model_.fifo().output().rd_valid;  // the FIFO's data are meaningful while readable
    const auto& f = o.frame;
    sb_.check(cyc, frames_seen_, [&] { return describe(in); },
              {{"m_byte_valid_o", d.m_byte_valid_o, o.byte_valid},
               {"m_byte_data_o", any ? d.m_byte_data_o : 0, any ? o.byte_data : 0},
               {"m_byte_flags_o", any ? d.m_byte_flags_o : 0, any ? o.byte_flags : 0},
               {"m_byte_gap_o", any ? d.m_byte_gap_o : 0, any ? o.byte_gap : 0},
               {"m_byte_time_o", any ? d.m_byte_time_o : 0, any ? o.byte_time : 0},
               {"m_frame_valid_o", d.m_frame_valid_o, f.valid},
               {"m_frame_data_o", d.m_frame_data_o, f.data},
               {"m_frame_first_o", d.m_frame_first_o, f.first},
               {"m_frame_last_o", d.m_frame_last_o, f.last},
               {"m_frame_time_o", d.m_frame_time_o, f.time},
               {"fifo_count_o", d.fifo_count_o, o.fifo_count},
               {"overrun_o", d.overrun_o, o.overrun},
               {"overrun_count_o", d.overrun_count_o, o.overrun_count},
               {"cnt_good_o", d.cnt_good_o, f.good},
               {"cnt_checksum_o", d.cnt_checksum_o, f.checksum_errors},
               {"cnt_skipped_o", d.cnt_skipped_o, f.skipped},
               {"cnt_overrun_o", d.cnt_overrun_o, f.overruns},
               {"cnt_line_err_o", d.cnt_line_err_o, f.line_errors}});
    // What came out, from the model (which the DUT matched or the check above failed).
    if (byte_taken) {
      bytes_read_.push_back(before);
      sb_.cover("overrun", before.byte_gap);
    }
    // (A full ring or a FIFO overrun in frame mode does not happen at line rates: tb_frame_asm and
    // tb_fifo drive those at full speed.)
    if (f.valid) {
      if (f.first) frame_.bytes.clear();
      frame_.bytes.push_back(f.data);
      frame_.time = f.time;
      if (f.last) {
        frames_.push_back(frame_);
        ++frames_seen_;
        sb_.cover("good_frame");
      }
    }
    sb_.cover("checksum_error", f.checksum_errors != before.frame.checksum_errors);
    sb_.cover("skipped", f.skipped != before.frame.skipped);
    sb_.cover("line_error", f.line_errors != before.frame.line_errors);
  }

  nf::tb::Rng& rng() { return rng_; }
  nf::tb::Scoreboard& sb() { return sb_; }
  const nf::tb::Options& options() const { return opt_; }
  std::uint64_t cycle_count() const { return tb_.cycle(); }
  const SerialPort& model() const { return model_; }
  std::vector<Frame>& frames() { return frames_; }
  std::vector<SerialPortOutput>& bytes_read() { return bytes_read_; }
  std::uint64_t bytes_in() const { return bytes_in_; }
  void count_bytes(std::uint64_t n) { bytes_in_ += n; }

  int finish() {
    std::cout << "tb_serial_port: " << tb_.cycle() << " cycles, " << bytes_in_ << " bytes on the line, " << frames_seen_
              << " frames out, " << static_cast<std::uint64_t>(tb_.cycles_per_second()) << " cycles/s\n";
    return sb_.verdict(std::cout);
  }

 private:
  std::string describe(const SerialPortInput& in) const {
    std::ostringstream os;
    os << "rxd_i " << in.rxd << " time_us_i " << in.time_us << " m_byte_ready_i " << in.byte_ready
       << " clear_overrun_i " << in.clear_overrun << " | inc " << cfg_.uart.baud_inc << " parity "
       << int(cfg_.uart.parity) << " stop2 " << cfg_.uart.stop2 << " frame_en " << cfg_.frame_en << " sync 0x"
       << std::hex << cfg_.frame.sync << std::dec << "/" << int(cfg_.frame.sync_len) << " len "
       << int(cfg_.frame.frame_len) << " checksum " << int(cfg_.frame.checksum) << " from "
       << int(cfg_.frame.checksum_from);
    return os.str();
  }

  nf::tb::Options opt_;
  nf::tb::Testbench<Vnf_serial_port> tb_;
  nf::tb::Scoreboard sb_;
  nf::tb::Rng rng_;
  SerialPort model_;
  SerialPortConfig cfg_;
  Frame frame_;
  std::vector<Frame> frames_;
  std::vector<SerialPortOutput> bytes_read_;
  std::uint64_t frames_seen_ = 0, bytes_in_ = 0;
};

// ---- Segments ------------------------------------------------------------------------------------

struct SegmentSpec {
  const FrameProfile* profile = &nf::ref::kFogProfile;
  double baud = 921600;
  double rate_error = 0;
  std::uint8_t parity = 0;
  bool stop2 = false;
  std::size_t frames = 100;
  double idle_bits = 0;     // between frames (0: back to back)
  double junk = 0;          // probability of junk bytes before a frame
  double false_header = 0;  // probability of a false header before a frame
  double corrupt = 0;       // probability a frame is sent with a bit flipped
  double glitch_rate = 0;   // random glitches per clock
  unsigned glitch_max = 1;
  double ber = 0;
  bool noise_burst = false;  // a burst of glitches in the middle of every tenth frame
  bool truth = true;         // clean line: frames must be frame_scan's over the bytes sent
  std::string name;
};

SerialPortConfig port_config(const SegmentSpec& s) {
  SerialPortConfig c;
  c.uart = UartConfig{nf::ref::serial::baud_increment(s.baud, kClock), s.parity, s.stop2};
  c.frame_en = true;
  c.frame = FrameAsmConfig::from(*s.profile);
  return c;
}

std::vector<std::uint8_t> make_frame(const FrameProfile& p, nf::tb::Rng& rng, std::uint8_t counter) {
  if (&p == &nf::ref::kFogProfile) {  // the FOG's own encoder
    nf::sim::FogFrameValues v;
    v.rate_radps = (rng.uniform() - 0.5) * 1e-3;
    v.t1_c = 20 + 10 * rng.uniform();
    v.aux = static_cast<std::uint32_t>(rng.next());
    v.counter = counter;
    const auto f = nf::sim::encode_fog_frame(v);
    return {f.begin(), f.end()};
  }
  if (&p == &nf::ref::kInclinometerProfile) {
    nf::sim::InclinometerFrameValues v;
    v.pitch_rad = (rng.uniform() - 0.5) * 0.1;
    v.roll_rad = (rng.uniform() - 0.5) * 0.1;
    const auto f = nf::sim::encode_inclinometer_frame(v);
    return {f.begin(), f.end()};
  }
  std::vector<std::uint8_t> f(p.frame_len);
  for (auto& b : f) b = static_cast<std::uint8_t>(rng.next());
  nf::sim::seal_frame(f.data(), p);
  return f;
}

void cover_profile(PortBench& b, const FrameProfile& p) {
  b.sb().cover(std::string("profile_") + (&p == &nf::ref::kFogProfile            ? "fog"
                                          : &p == &nf::ref::kInclinometerProfile ? "inclinometer"
                                                                                 : p.name));
}

// Runs one frame-mode segment; returns the frame statistics (sent frames vs frames received).
FrameStats run_frames(PortBench& b, const SegmentSpec& s) {
  auto& rng = b.rng();
  b.configure(port_config(s));
  b.sb().cover("frame_mode");
  cover_profile(b, *s.profile);
  if (s.idle_bits == 0) b.sb().cover("back_to_back_frames");
  UartLineConfig lc;
  lc.clock_hz = kClock;
  lc.baud = s.baud;
  lc.rate_error = s.rate_error;
  lc.parity = nf::ref::serial::parity_enabled(s.parity) ? s.parity : 0;
  lc.stop_bits = s.stop2 ? 2 : 1;
  lc.start_clock = 5 + 20 * rng.uniform();
  UartLine line(lc, rng.next());
  line.set_bit_error_rate(s.ber);
  if (s.glitch_rate > 0) {
    line.set_glitches(s.glitch_rate, s.glitch_max);
    b.sb().cover("glitches");
  }
  if (s.ber > 0) b.sb().cover("bit_errors");
  const std::uint64_t base = b.cycle_count();  // line clock 0
  std::vector<ScanByte> sent_bytes;
  std::vector<double> sent_starts;                  // start clock of every byte (line clock)
  std::vector<std::vector<std::uint8_t>> intended;  // the good frames meant to arrive
  b.frames().clear();
  std::size_t n = 0;
  auto send = [&](std::uint8_t v, double idle_before = 0, double glitch_at = -1, unsigned glitch_clocks = 0) {
    UartChar c{v, idle_before};
    c.glitch_at = glitch_at;
    c.glitch_clocks = glitch_clocks;
    line.send(c);
    sent_bytes.push_back(ScanByte{v, false, false});
    sent_starts.push_back(line.sent().back().start_clock);
    line.sent().clear();
  };
  auto top_up = [&] {
    while (n < s.frames && line.queued_until() < static_cast<double>(line.clock()) + 100 * line.bit_clocks()) {
      if (rng.chance(s.junk)) {
        for (std::int64_t j = rng.range(1, 12); j > 0; --j) send(static_cast<std::uint8_t>(rng.next()));
      }
      if (rng.chance(s.false_header)) {
        for (std::size_t j = 0; j < s.profile->sync_len; ++j) send(s.profile->sync[j]);
        for (std::int64_t j = rng.range(0, s.profile->frame_len - 1); j > 0; --j)
          send(static_cast<std::uint8_t>(rng.next()));
      }
      auto f = make_frame(*s.profile, rng, static_cast<std::uint8_t>(n));
      const bool corrupt = rng.chance(s.corrupt);
      if (corrupt)
        f[static_cast<std::size_t>(rng.range(0, f.size() - 1))] ^= static_cast<std::uint8_t>(1u << rng.range(0, 7));
      if (!corrupt) intended.push_back(f);
      const bool burst = s.noise_burst && n % 10 == 5;
      for (std::size_t j = 0; j < f.size(); ++j) {
        const double idle = j == 0 ? s.idle_bits : 0.0;
        if (burst && j == f.size() / 2) {
          send(f[j], idle, 2.3, static_cast<unsigned>(3 * line.bit_clocks()));  // three bits inverted
        } else {
          send(f[j], idle);
        }
      }
      ++n;
    }
  };
  top_up();
  b.count_bytes(0);
  while (n < s.frames || static_cast<double>(line.clock()) < line.queued_until() + 4 * 12 * line.bit_clocks()) {
    b.cycle(line.next());
    if ((line.clock() & 1023) == 0) top_up();
  }
  // A random glitch in the tail may have started a character: let it end on a quiet line, or it
  // would end under the next segment's configuration and count there.
  while (b.model().rx().state() != nf::ref::serial::UartRx::State::Idle) b.cycle(true);
  for (int i = 0; i < 200; ++i) b.cycle(true);  // the last frame leaves the assembler
  b.count_bytes(sent_bytes.size());

  // Statistics: intended frames received (by content), frames received that were never sent.
  FrameStats st;
  st.sent = intended.size();
  st.received = b.frames().size();
  {
    std::size_t j = 0;
    for (const auto& fr : b.frames()) {
      std::size_t k = j;
      while (k < intended.size() && intended[k] != fr.bytes) ++k;
      if (k < intended.size()) {
        st.lost += k - j;
        j = k + 1;
      } else {
        ++st.false_frames;
      }
    }
    st.lost += intended.size() - j;
  }
  if (s.truth) {
    const auto scan = nf::ref::serial::scan_frames(sent_bytes, *s.profile);
    b.sb().check(b.cycle_count(), 0,
                 [&] { return "segment " + s.name + ": frames out vs frame_scan of the bytes sent"; },
                 {{"truth.frames", static_cast<std::int64_t>(b.frames().size()),
                   static_cast<std::int64_t>(scan.frames.size())}});
    for (std::size_t i = 0; i < b.frames().size() && i < scan.frames.size(); ++i) {
      const auto& fr = b.frames()[i];
      const std::size_t at = scan.frames[i];
      bool same = fr.bytes.size() == s.profile->frame_len;
      for (std::size_t m = 0; same && m < fr.bytes.size(); ++m) same = fr.bytes[m] == sent_bytes[at + m].data;
      // The start-bit time of the first byte: tick 1 comes 3 clocks (synchronizer, tick register)
      // and up to one tick after the edge.
      const double edge = static_cast<double>(base) + sent_starts[at];
      const double tick = (1 << 24) / static_cast<double>(b.config().uart.baud_inc);
      const auto lo = kTimeBase + static_cast<std::uint32_t>(std::floor((edge + 1) / kClocksPerUs));
      const auto hi = kTimeBase + static_cast<std::uint32_t>(std::floor((edge + 4 + tick) / kClocksPerUs));
      b.sb().check(b.cycle_count(), i,
                   [&] { return "segment " + s.name + ": frame " + std::to_string(i) + " vs the line"; },
                   {{"truth.frame_bytes", same, 1}, {"truth.frame_time_in_window", fr.time >= lo && fr.time <= hi, 1}});
      b.sb().cover("truth_frames");
    }
  }
  return st;
}

// Byte mode: a DSP that reads with probability `ready_p` per clock, with a stall of `stall_bytes`
// character times every `stall_every` bytes. Checks the bytes read against the bytes sent.
void run_bytes(PortBench& b, double baud, std::uint8_t parity, bool stop2, std::size_t bytes, double ready_p,
               std::size_t stall_every, double stall_chars, bool errors, const std::string& name) {
  auto& rng = b.rng();
  SerialPortConfig c;
  c.uart = UartConfig{nf::ref::serial::baud_increment(baud, kClock), parity, stop2};
  c.frame_en = false;
  c.frame = FrameAsmConfig::from(nf::ref::kFogProfile);
  b.configure(c);
  b.sb().cover("byte_mode");
  UartLineConfig lc;
  lc.clock_hz = kClock;
  lc.baud = baud;
  lc.rate_error = (rng.uniform() * 2 - 1) * 0.02;
  lc.parity = nf::ref::serial::parity_enabled(parity) ? parity : 0;
  lc.stop_bits = stop2 ? 2 : 1;
  lc.start_clock = 5;
  UartLine line(lc, rng.next());
  b.bytes_read().clear();
  const std::uint32_t ovr0 = b.model().output().overrun_count;
  // An overrun at the end of an earlier segment leaves the gap bit pending for the next byte stored:
  // the first byte of this segment then carries it although none of this segment's bytes was lost.
  const bool gap_from_before = b.model().fifo().gap_pending();
  std::vector<std::uint8_t> sent;
  std::vector<bool> flagged;
  std::size_t i = 0;
  auto top_up = [&] {
    while (i < bytes && line.queued_until() < static_cast<double>(line.clock()) + 40 * line.bit_clocks()) {
      const auto v = static_cast<std::uint8_t>(i * 7 + 1);  // consecutive bytes differ: a loss shows
      UartChar ch{v};
      if (errors) {
        const int e = static_cast<int>(rng.range(0, 3));
        ch.bad_parity = e == 0 && nf::ref::serial::parity_enabled(parity);
        ch.bad_stop = e == 1;
        ch.stop_bits = ch.bad_stop ? 1 : 0;
      }
      line.send(ch);
      if (ch.bad_stop) line.idle(1);
      sent.push_back(v);
      ++i;
    }
  };
  top_up();
  const double char_clocks = line.bit_clocks() * 12;
  auto stall_until = 0.0;
  while (i < bytes || static_cast<double>(line.clock()) < line.queued_until() + 3 * char_clocks) {
    const double t = static_cast<double>(line.clock());
    if (stall_every != 0 && i % stall_every == 0 && t > stall_until + char_clocks)
      stall_until = t + stall_chars * char_clocks;
    const bool ready = t >= stall_until && rng.chance(ready_p);
    b.cycle(line.next(), ready, rng.chance(0.001));
    if ((line.clock() & 255) == 0) top_up();
    if (b.model().fifo().output().full && !b.model().output().overrun) b.sb().cover("fifo_full_no_overrun");
  }
  while (b.model().output().byte_valid) b.cycle(true, true);  // drain
  b.count_bytes(sent.size());
  // Bytes read: the sent sequence minus the dropped ones, the gap bit exactly after each loss.
  const auto& got = b.bytes_read();
  std::size_t j = 0, dropped = 0;
  bool ok = true;
  for (const auto& g : got) {
    std::size_t k = j;
    while (k < sent.size() && sent[k] != g.byte_data) ++k;
    const bool gap_expected = k > j || (&g == &got.front() && gap_from_before);
    if (k == sent.size() || gap_expected != g.byte_gap) {
      ok = false;
      break;
    }
    dropped += k - j;
    j = k + 1;
  }
  dropped += sent.size() - j;
  const std::uint32_t ovr = b.model().output().overrun_count - ovr0;
  b.sb().check(
      b.cycle_count(), 0, [&] { return "byte segment " + name + ": bytes read vs sent"; },
      {{"truth.bytes_in_order", ok, 1},
       {"truth.dropped_is_overrun_count", static_cast<std::int64_t>(dropped), static_cast<std::int64_t>(ovr)}});
  b.sb().cover("truth_bytes");
}

// The field failure mode: the FIFO filled to the top by bytes with parity errors, framing errors
// and a break (the DSP not reading): no overrun; the next byte finds no room: one overrun; then the
// DSP reads everything and the byte after the loss carries the gap bit.
// The directed FIFO cases' start: byte mode at 921600 (parity as given), the FOG profile, the FIFO
// read empty and the overrun flag cleared; the line that feeds it.
SerialPortConfig start_byte_mode(PortBench& b, std::uint8_t parity, UartLineConfig& lc) {
  SerialPortConfig c;
  c.uart = UartConfig{nf::ref::serial::baud_increment(921600, kClock), parity, false};
  c.frame_en = false;
  c.frame = FrameAsmConfig::from(nf::ref::kFogProfile);
  b.configure(c);
  for (int i = 0; i < 50; ++i) b.cycle(true, true, i == 0);  // empty, overrun flag cleared
  lc.baud = 921600;
  lc.parity = parity;
  lc.start_clock = 5;
  return c;
}

void fifo_full_of_errors(PortBench& b) {
  UartLineConfig lc;
  start_byte_mode(b, 1, lc);
  UartLine line(lc, 1);
  const std::uint32_t ovr0 = b.model().output().overrun_count;
  const unsigned depth = 1u << nf::ref::serial::kPortFifoDepthLog2;
  for (unsigned i = 0; i < depth; ++i) {
    if (i % 3 == 0) line.send(UartChar{static_cast<std::uint8_t>(i + 1), 0, true, false});
    if (i % 3 == 1) {
      line.send(UartChar{static_cast<std::uint8_t>(i + 1), 0, false, true});
      line.idle(1);
    }
    if (i % 3 == 2) {
      line.line_break(14);
      line.idle(1);
    }
  }
  while (static_cast<double>(line.clock()) < line.queued_until() + 30 * line.bit_clocks()) b.cycle(line.next(), false);
  const auto& o = b.model().output();
  b.sb().check(b.cycle_count(), 0, [&] { return "FIFO filled by bytes with error flags"; },
               {{"directed.fifo_count", o.fifo_count, depth},
                {"directed.overrun_o", o.overrun, 0},
                {"directed.overrun_count", o.overrun_count - ovr0, 0}});
  b.sb().cover("fifo_full_no_overrun", o.fifo_count == depth && !o.overrun);
  line.send(UartChar{0x77, 0, true, false});  // a byte with a parity error and no room
  while (static_cast<double>(line.clock()) < line.queued_until() + 30 * line.bit_clocks()) b.cycle(line.next(), false);
  b.sb().check(b.cycle_count(), 0, [&] { return "one more byte, no room"; },
               {{"directed.overrun_o", b.model().output().overrun, 1},
                {"directed.overrun_count", b.model().output().overrun_count - ovr0, 1}});
  b.bytes_read().clear();
  while (b.model().output().byte_valid) b.cycle(true, true);
  line.send(0x66);
  while (static_cast<double>(line.clock()) < line.queued_until() + 30 * line.bit_clocks()) b.cycle(line.next(), false);
  const auto after = b.model().output();
  b.sb().check(b.cycle_count(), 0, [&] { return "the byte after the loss"; },
               {{"directed.bytes_read", static_cast<std::int64_t>(b.bytes_read().size()), depth},
                {"directed.gap", after.byte_gap, 1},
                {"directed.data", after.byte_data, 0x66}});
  while (b.model().output().byte_valid) b.cycle(true, true);
  b.count_bytes(depth + 2);
}

void print_stats(const std::string& what, const FrameStats& st) {
  std::cout << "tb_serial_port: " << what << ": " << st.sent << " frames sent, " << st.received << " received, "
            << st.lost << " lost, " << st.false_frames << " false\n";
}

// A gap in the middle of a frame candidate (found by the coverage report, docs/coverage.md: nf_frame_asm's
// "b_gap && k != 0" branch was never reached through the port, only in tb_frame_asm): in byte mode the
// DSP does not read while a FOG header and 14 more bytes fill the 16-word FIFO and one more byte is lost;
// then frame mode: the assembler takes the 16 bytes as the start of a frame, and the next byte arrives
// with the gap bit, in the middle of that candidate. The scan must restart at it, counting the 16 bytes
// before it as skipped, and then the byte itself, which is no header: 17 (every output is also
// compared with the model every clock).
void gap_mid_frame(PortBench& b) {
  UartLineConfig lc;
  SerialPortConfig c = start_byte_mode(b, 0, lc);
  UartLine line(lc, 2);
  const unsigned depth = 1u << nf::ref::serial::kPortFifoDepthLog2;
  for (unsigned i = 0; i <= depth; ++i) line.send(i == 0 ? 0xEB : i == 1 ? 0x90 : static_cast<std::uint8_t>(i));
  while (static_cast<double>(line.clock()) < line.queued_until() + 30 * line.bit_clocks()) b.cycle(line.next(), false);
  b.sb().check(b.cycle_count(), 0, [&] { return "FIFO full, one byte lost"; },
               {{"directed.gap.overrun_o", b.model().output().overrun, 1}});
  const std::uint32_t skipped0 = b.model().output().frame.skipped;
  c.frame_en = true;
  b.configure(c);
  for (int i = 0; i < 200; ++i) b.cycle(true, false);  // the assembler takes the 16 bytes
  line.send(0x55);                                     // stored with the gap bit
  while (static_cast<double>(line.clock()) < line.queued_until() + 30 * line.bit_clocks()) b.cycle(line.next(), false);
  const std::uint32_t skipped = b.model().output().frame.skipped - skipped0;
  b.sb().cover("gap_mid_frame", skipped == depth + 1);
  b.sb().check(b.cycle_count(), 0, [&] { return "a gap after 16 bytes of a frame candidate"; },
               {{"directed.gap.skipped", skipped, depth + 1}});
  b.count_bytes(depth + 2);
}

void directed(PortBench& b) {
  SegmentSpec s;
  s.name = "fog_921600_back_to_back";
  s.frames = 300;
  print_stats(s.name, run_frames(b, s));

  s = SegmentSpec{};
  s.profile = &nf::ref::kInclinometerProfile;
  s.baud = 115200;
  s.frames = 12;
  s.rate_error = -0.02;
  s.name = "inclinometer_115200";
  print_stats(s.name, run_frames(b, s));

  s = SegmentSpec{};
  s.baud = 2e6;
  s.frames = 300;
  s.false_header = 0.5;
  s.junk = 0.3;
  s.corrupt = 0.2;
  s.name = "fog_false_headers_junk_corrupt";
  print_stats(s.name, run_frames(b, s));

  for (const FrameProfile* p : kProfiles) {
    s = SegmentSpec{};
    s.profile = p;
    s.baud = 2e6;
    s.frames = 100;
    s.noise_burst = true;
    s.truth = false;
    s.name = std::string("split_by_noise_") + p->name;
    const FrameStats st = run_frames(b, s);
    print_stats(s.name, st);
    // Each burst breaks one frame, at most the one after it too (resynchronisation); nothing else.
    // A one-byte checksum passes about one corrupted candidate in 256: false frames are asserted
    // absent only behind a CRC (a CRC-16 passes one in 65536; ten bursts never get there).
    const bool crc =
        p->checksum == nf::ref::ChecksumKind::Crc16Ccitt || p->checksum == nf::ref::ChecksumKind::Crc32Mpeg2;
    b.sb().check(b.cycle_count(), 0, [&] { return s.name + ": frames lost to the noise bursts"; },
                 {{"directed.lost_at_most_2_per_burst", st.lost <= 2 * (s.frames / 10), 1},
                  {"directed.no_false_frame_behind_crc", crc ? static_cast<std::int64_t>(st.false_frames) : 0, 0}});
  }

  s = SegmentSpec{};
  s.profile = &kLateSumProfile;
  s.baud = 2e6;
  s.frames = 30;
  s.false_header = 0.3;
  s.corrupt = 0.2;
  s.name = "late_sum_sync4";
  print_stats(s.name, run_frames(b, s));

  s = SegmentSpec{};
  s.baud = 2e6;
  s.frames = 200;
  s.glitch_rate = 1.0 / 4000;
  s.glitch_max = 8;
  s.truth = false;
  s.name = "fog_random_glitches";
  print_stats(s.name, run_frames(b, s));

  fifo_full_of_errors(b);
  gap_mid_frame(b);
  run_bytes(b, 921600, 0, false, 400, 1.0, 0, 0, false, "dsp_always_ready");
  run_bytes(b, 2e6, 2, true, 600, 0.01, 100, 40, true, "dsp_stalls_with_errors");

  // BER 1e-3: the FOG's sum mod 255 (false frames reported) and a CRC-32 profile (none may pass:
  // a CRC-32 lets one random candidate in 4e9 through; a CRC-16's one in 65536 would make this a
  // one-in-a-hundred-runs failure, so bench/serial/serial_ber measures CRC-16 on 10^5 frames).
  for (const FrameProfile* p : {&nf::ref::kFogProfile, &kCrc32Profile}) {
    s = SegmentSpec{};
    s.profile = p;
    s.baud = 2e6;
    s.frames = 1500;
    s.ber = 1e-3;
    s.truth = false;
    s.name = std::string("ber_1e-3_") + p->name;
    const FrameStats st = run_frames(b, s);
    print_stats(s.name, st);
    if (p->checksum == nf::ref::ChecksumKind::Crc32Mpeg2) {
      b.sb().check(b.cycle_count(), 0, [&] { return s.name + ": false frames"; },
                   {{"directed.crc_false_frames", static_cast<std::int64_t>(st.false_frames), 0}});
    }
  }
}

void randomised(PortBench& b, std::uint64_t bytes) {
  auto& rng = b.rng();
  int n_seg = 0;
  const std::uint64_t start = b.bytes_in();
  FrameStats ber_total;
  while (b.bytes_in() - start < bytes) {
    if (rng.chance(0.15)) {
      run_bytes(b, rng.chance(0.5) ? 2e6 : 921600, static_cast<std::uint8_t>(rng.range(0, 2)), rng.chance(0.3),
                static_cast<std::size_t>(rng.range(100, 800)), rng.chance(0.5) ? 1.0 : 0.02,
                static_cast<std::size_t>(rng.range(0, 1) * rng.range(20, 200)), rng.uniform() * 30, rng.chance(0.3),
                "random#" + std::to_string(n_seg++));
      continue;
    }
    SegmentSpec s;
    s.profile = kProfiles[rng.range(0, std::size(kProfiles) - 1)];
    const double r = rng.uniform();
    s.baud = r < 0.5 ? 2e6 : r < 0.85 ? 921600 : r < 0.97 ? 100e6 / 16 / (1.05 + rng.uniform()) : 115200;
    s.rate_error = (rng.uniform() * 2 - 1) * 0.03;
    s.parity = static_cast<std::uint8_t>(rng.range(0, 2));
    s.stop2 = rng.chance(0.2);
    s.frames = static_cast<std::size_t>(s.baud < 2e5 ? rng.range(3, 10) : rng.range(20, 200));
    s.idle_bits = rng.chance(0.5) ? 0.0 : rng.uniform() * 20;
    s.junk = rng.uniform() * 0.3;
    s.false_header = rng.uniform() * 0.3;
    s.corrupt = rng.uniform() * 0.2;
    const int kind = static_cast<int>(rng.range(0, 5));
    if (kind == 4) {
      s.glitch_rate = 1.0 / (500 + rng.uniform() * 5000);
      s.glitch_max = static_cast<unsigned>(rng.range(1, 12));
      s.truth = false;
    } else if (kind == 5) {
      s.ber = 1e-3;
      s.truth = false;
    }
    s.name = "random#" + std::to_string(n_seg++) + " " + s.profile->name;
    const FrameStats st = run_frames(b, s);
    if (s.ber > 0) {
      ber_total.sent += st.sent;
      ber_total.received += st.received;
      ber_total.lost += st.lost;
      ber_total.false_frames += st.false_frames;
    }
  }
  print_stats("randomised BER 1e-3 segments, all profiles", ber_total);
}

}  // namespace

int main(int argc, char** argv) {
  const nf::tb::Options opt = nf::tb::parse_options(argc, argv, "tb_serial_port");
  PortBench b(opt, argc, argv);
  directed(b);
  const std::uint64_t directed_bytes = b.bytes_in();
  randomised(b, opt.samples != 0 ? opt.samples : 350'000);
  std::cout << "tb_serial_port: " << directed_bytes << " bytes in the directed cases, " << b.bytes_in() - directed_bytes
            << " in the randomised part\n";
  return b.finish();
}
