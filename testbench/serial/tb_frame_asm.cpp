// Verilator testbench of nf_frame_asm (nf_frame_engine on one port): the RTL against the cycle model
// nf::ref::serial::FrameEngine on one port (FrameAsm ticked at every fourth edge), every output on
// every clock cycle, fed byte by byte at full speed (a byte offered every clock, so re-scans fill
// the ring and stall the input) down to sparse; and at the end of each segment
// the frames and counters against refmodel/serial/frame_scan.hpp over the bytes offered.
// Profiles: the FOG's, the inclinometer's, and test profiles of every checksum kind, 1 to 4 sync
// bytes, repeated header bytes, a checksum that starts late (byte 60 of 63) and the longest frame
// (64 bytes). Streams: good frames, corrupted frames, false headers with a good frame inside their
// extent, junk, bytes with line errors, bytes with the gap bit: one segment of every profile at
// three rates, then random segments, --samples N bytes in all (default 10^6); then every counter
// through bit 16 (66000 events of each kind at a byte a clock).
//
//   tb_frame_asm [--seed N] [--samples N] [--trace FILE.fst [--trace-from CYCLE]] [--quiet]

#include <Vnf_frame_asm.h>

#include <cstdint>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "refmodel/serial/frame_asm.hpp"
#include "refmodel/serial/frame_engine.hpp"
#include "refmodel/serial/frame_profile.hpp"
#include "refmodel/serial/frame_scan.hpp"
#include "sim/sensor_frames.hpp"
#include "testbench/common/options.hpp"
#include "testbench/common/rng.hpp"
#include "testbench/common/scoreboard.hpp"
#include "testbench/common/testbench.hpp"
#include "testbench/serial/frame_streams.hpp"

namespace {

using nf::ref::ChecksumKind;
using nf::ref::FrameProfile;
using nf::ref::serial::FrameAsmConfig;
using nf::ref::serial::FrameAsmInput;
using nf::ref::serial::FrameAsmOutput;
using nf::ref::serial::FrameEngine;
using nf::tb::frames::InByte;
using nf::tb::frames::kProfiles;
using nf::tb::frames::kShortProfile;
using nf::tb::frames::repeated;
using nf::tb::frames::stream;

class AsmBench {
 public:
  AsmBench(const nf::tb::Options& opt, int argc, char** argv)
      : tb_(opt, argc, argv), sb_("nf_frame_asm", opt.inject_mismatch), rng_(opt.seed) {
    for (const char* p : {"good_frame", "checksum_error", "rescan_finds_frame", "line_error", "gap", "ring_full_stall",
                          "crc16", "crc32", "sum255", "sum256", "xor", "sync1", "sync2", "sync3", "sync4",
                          "frame_len_64", "truth_segment", "invalid_profile_recovered"}) {
      sb_.declare(p);
    }
  }

  void start(const FrameProfile& p) {
    tb_.reset();
    model_.reset();
    cfg_ = FrameAsmConfig::from(p);
    profile_ = &p;
    frames_.clear();
    const char* kinds[] = {"sum256", "sum255", "xor", "crc16", "crc32"};
    sb_.cover(kinds[static_cast<int>(p.checksum)]);
    sb_.cover("sync" + std::to_string(p.sync_len));
    sb_.cover("frame_len_64", p.frame_len == 64);
  }

  // The DUT's inputs for the next edge.
  void drive(const FrameAsmInput& in, const FrameAsmConfig& c) {
    auto& d = tb_.dut();
    d.s_valid_i = in.valid;
    d.s_data_i = in.data;
    d.s_time_i = in.time;
    d.s_err_i = in.err;
    d.s_gap_i = in.gap;
    d.cfg_sync_i = c.sync;
    d.cfg_sync_len_i = c.sync_len;
    d.cfg_frame_len_i = c.frame_len;
    d.cfg_checksum_i = c.checksum;
    d.cfg_checksum_from_i = c.checksum_from;
  }

  void cycle(const FrameAsmInput& in) {
    auto& d = tb_.dut();
    drive(in, cfg_);
    const FrameAsmOutput before = model_.port_output(0);
    const std::uint64_t cyc = tb_.cycle();
    tb_.tick();
    model_.tick({in}, {cfg_});
    const FrameAsmOutput o = model_.port_output(0);
    sb_.check(cyc, frames_total_, [&] { return describe(in); },
              {{"s_ready_o", d.s_ready_o, o.ready},
               {"m_valid_o", d.m_valid_o, o.valid},
               {"m_data_o", d.m_data_o, o.data},
               {"m_first_o", d.m_first_o, o.first},
               {"m_last_o", d.m_last_o, o.last},
               {"m_time_o", d.m_time_o, o.time},
               {"cnt_good_o", d.cnt_good_o, o.good},
               {"cnt_checksum_o", d.cnt_checksum_o, o.checksum_errors},
               {"cnt_skipped_o", d.cnt_skipped_o, o.skipped},
               {"cnt_overrun_o", d.cnt_overrun_o, o.overruns},
               {"cnt_line_err_o", d.cnt_line_err_o, o.line_errors}});
    if (in.valid && !before.ready) sb_.cover("ring_full_stall");
    if (o.checksum_errors != before.checksum_errors) {
      sb_.cover("checksum_error");
      rescan_pending_ = true;
    }
    sb_.cover("line_error", o.line_errors != before.line_errors);
    sb_.cover("gap", o.overruns != before.overruns);
    if (o.valid && o.last) {
      sb_.cover("good_frame");
      sb_.cover("rescan_finds_frame", rescan_pending_ && model_.port(0).held() < profile_->frame_len);
      rescan_pending_ = false;
      ++frames_total_;
    }
    if (o.valid && o.first) frames_.push_back(o.time);
  }

  // Offers the bytes with probability `busy` per clock; then checks against frame_scan.
  void run(const std::vector<InByte>& bytes, double busy) {
    std::size_t next = 0;
    while (next < bytes.size()) {
      FrameAsmInput in;
      if (rng_.chance(busy)) {
        const auto& b = bytes[next];
        in = FrameAsmInput{true, b.data, b.time, b.err, b.gap};
      }
      const bool ready = model_.port_output(0).ready;
      cycle(in);
      if (in.valid && ready) ++next;
    }
    for (unsigned i = 0; i < nf::ref::serial::kFrameEngineMinSlots * (3 * 64 + 10); ++i) cycle(FrameAsmInput{});
    const auto scan = nf::ref::serial::scan_frames(bytes, *profile_);
    const FrameAsmOutput o = model_.port_output(0);
    std::int64_t time_ok = frames_.size() == scan.frames.size();
    for (std::size_t i = 0; time_ok && i < frames_.size(); ++i) time_ok = frames_[i] == bytes[scan.frames[i]].time;
    sb_.check(tb_.cycle(), 0, [&] { return std::string("segment on ") + profile_->name + ": model vs frame_scan"; },
              {{"truth.good", o.good, static_cast<std::int64_t>(scan.frames.size())},
               {"truth.checksum_errors", o.checksum_errors, scan.checksum_errors},
               {"truth.skipped", o.skipped, scan.skipped},
               {"truth.held", model_.port(0).held(), static_cast<std::int64_t>(scan.held)},
               {"truth.frame_times", time_ok, 1}});
    sb_.cover("truth_segment");
    bytes_ += bytes.size();
  }

  // The register map's reset profile (frame_len 0, not valid: no frame can end, so on a ring of
  // sync bytes the scanner runs k through its 6-bit wrap, again and again), then the short profile
  // written without a reset: frames must come out. The RTL alone: the model's contract keeps the profile
  // valid and constant while bytes come in. (An s + k register that missed k's wrap left the
  // scanner at the ring's end and the port jammed until reset.)
  void recovers_after_an_invalid_profile() {
    tb_.reset();
    auto& d = tb_.dut();
    auto clock = [&](const FrameAsmConfig& c, bool valid) {
      drive(FrameAsmInput{valid, 0x81, 0, false, false}, c);
      tb_.tick();
    };
    const FrameAsmConfig good = FrameAsmConfig::from(kShortProfile);  // 81 81: a frame
    FrameAsmConfig reset_value = good;
    reset_value.frame_len = 0;
    // The port steps at one edge in kSlots: 1000 steps under each profile, every other one with a byte.
    constexpr int kSlots = static_cast<int>(nf::ref::serial::kFrameEngineMinSlots);
    bool ready_seen = false;  // s_ready_o in the last slot: the ring not full
    for (int i = 0; i < 1000 * kSlots; ++i) {
      clock(reset_value, true);
      if (i >= 999 * kSlots) ready_seen = ready_seen || d.s_ready_o;
    }
    const std::int64_t stalled = ready_seen ? 0 : 1, good_before = d.cnt_good_o;
    for (int i = 0; i < 10 * kSlots; ++i) clock(good, false);
    for (int i = 0; i < 1000 * kSlots; ++i) clock(good, i % (2 * kSlots) < kSlots);
    const std::int64_t found = static_cast<std::int64_t>(d.cnt_good_o) - good_before;
    sb_.check(tb_.cycle(), 0, [&] { return "frames after the reset profile: " + std::to_string(found); },
              {{"ring_full_under_reset_profile", stalled, 1}, {"recovered", found >= 200, 1}});
    sb_.cover("invalid_profile_recovered", found >= 200);
  }

  nf::tb::Rng& rng() { return rng_; }
  std::uint64_t bytes() const { return bytes_; }
  FrameAsmOutput counts() const { return model_.port_output(0); }
  // A count the model (which the RTL matched every clock) must have reached.
  void expect_at_least(const std::string& what, std::int64_t got, std::int64_t least) {
    sb_.check(tb_.cycle(), 0,
              [&] { return what + " >= " + std::to_string(least) + " (got " + std::to_string(got) + ")"; },
              {{what.c_str(), got >= least, 1}});
  }
  int finish() {
    std::cout << "tb_frame_asm: " << tb_.cycle() << " cycles, " << bytes_ << " bytes in, " << frames_total_
              << " frames out, " << static_cast<std::uint64_t>(tb_.cycles_per_second()) << " cycles/s\n";
    return sb_.verdict(std::cout);
  }

 private:
  std::string describe(const FrameAsmInput& in) const {
    std::ostringstream os;
    os << "s_valid_i " << in.valid << " s_data_i " << int(in.data) << " s_err_i " << in.err << " s_gap_i " << in.gap
       << " s_time_i " << in.time << " | profile " << profile_->name;
    return os.str();
  }

  nf::tb::Testbench<Vnf_frame_asm> tb_;
  nf::tb::Scoreboard sb_;
  nf::tb::Rng rng_;
  FrameEngine model_{1};
  FrameAsmConfig cfg_;
  const FrameProfile* profile_ = &nf::ref::kFogProfile;
  std::vector<std::uint32_t> frames_;
  std::uint64_t frames_total_ = 0, bytes_ = 0;
  bool rescan_pending_ = false;
};

}  // namespace

int main(int argc, char** argv) {
  const nf::tb::Options opt = nf::tb::parse_options(argc, argv, "tb_frame_asm");
  AsmBench b(opt, argc, argv);
  const std::uint64_t target = opt.samples != 0 ? opt.samples : 1'000'000;
  // Every profile at full speed, half speed and sparse first; then random segments.
  for (const FrameProfile* p : kProfiles) {
    for (double busy : {1.0, 0.5, 0.05}) {
      b.start(*p);
      b.run(stream(*p, 40, b.rng()), busy);
    }
  }
  while (b.bytes() < target) {
    const FrameProfile* p = kProfiles[b.rng().range(0, std::size(kProfiles) - 1)];
    b.start(*p);
    const double busy = b.rng().chance(0.5) ? 1.0 : b.rng().uniform();
    b.run(stream(*p, static_cast<std::size_t>(b.rng().range(50, 800)), b.rng()), busy);
  }
  // The counters through bit 16, at a byte a clock on the 2-byte profile (bits 31:17 need 2^17
  // events and more of one kind: docs/coverage.md waives them): 66000 good frames (81 81: the sum of
  // 81 is 81); 66000 candidates with a wrong checksum (81 00); 66000 bytes with a line error and the
  // gap bit (the overrun, line-error and skip counters). Every output against the model every
  // clock, the counts against frame_scan at the end of each.
  b.start(kShortProfile);
  b.run(repeated(66000, {0x81, 0x81}, false, false), 1.0);
  b.expect_at_least("burst.cnt_good_o", b.counts().good, 1 << 16);
  b.start(kShortProfile);
  b.run(repeated(66000, {0x81, 0x00}, false, false), 1.0);
  b.expect_at_least("burst.cnt_checksum_o", b.counts().checksum_errors, 1 << 16);
  b.start(kShortProfile);
  b.run(repeated(66000, {0x81}, true, true), 1.0);
  b.expect_at_least("burst.cnt_overrun_o", b.counts().overruns, 1 << 16);
  b.expect_at_least("burst.cnt_line_err_o", b.counts().line_errors, 1 << 16);
  b.expect_at_least("burst.cnt_skipped_o", b.counts().skipped, 1 << 16);
  b.recovers_after_an_invalid_profile();
  return b.finish();
}
