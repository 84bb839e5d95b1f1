// Verilator testbench of nf_frame_engine (six ports; NF_FRAME_ENGINE_PORTS others): the RTL against
// the cycle model nf::ref::serial::FrameEngine (one FrameAsm a port, each ticked in its slot; with
// fewer than four ports the other slots are empty), every output on every clock
// cycle: s_ready_o, the shared stream (m_valid_o, m_port_o, m_data_o, m_first_o, m_last_o,
// m_time_o) and the 30 counters. Each segment gives every port a profile and a stream of its own
// (tb_frame_asm's profiles and streams, testbench/serial/frame_streams.hpp) at a rate of its own,
// from a byte offered every clock (the ring fills on re-scans and the input stalls) to sparse,
// some ports idle; at the end of each segment each port's counts, held bytes and frame times
// against refmodel/serial/frame_scan.hpp over the bytes it took. The first segments give every
// port the same profile at full rate; --samples N bytes in all (default 6 * 10^5). Then directed
// segments: a line error at k = 63 (64 bytes skipped), every counter through bit 16 on every port;
// last, every port under a profile with frame_len 0 (the register map's reset value of the
// field), then a valid one without a reset.
//
//   tb_frame_engine [--seed N] [--samples N] [--trace FILE.fst [--trace-from CYCLE]] [--quiet]

#include <Vnf_frame_engine.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <initializer_list>
#include <iostream>
#include <sstream>
#include <string>
#include <type_traits>
#include <vector>

#include "refmodel/serial/frame_engine.hpp"
#include "refmodel/serial/frame_scan.hpp"
#include "testbench/common/options.hpp"
#include "testbench/common/rng.hpp"
#include "testbench/common/scoreboard.hpp"
#include "testbench/common/testbench.hpp"
#include "testbench/serial/frame_streams.hpp"

namespace {

using nf::ref::FrameProfile;
using nf::ref::serial::FrameAsmConfig;
using nf::ref::serial::FrameAsmInput;
using nf::ref::serial::FrameEngine;
using nf::ref::serial::FrameEngineOutput;
using nf::tb::frames::InByte;
using nf::tb::frames::kProfiles;

// The engine's NPorts: 6 as in the top (tb_frame_engine), 4 (tb_frame_engine4: the pipeline with no
// slack, R reading the slice E has just written).
#ifndef NF_FRAME_ENGINE_PORTS
#define NF_FRAME_ENGINE_PORTS 6
#endif
constexpr unsigned kPorts = NF_FRAME_ENGINE_PORTS;
constexpr unsigned kSlots = kPorts < 4 ? 4 : kPorts;  // the engine's slots (fewer ports: some empty)
// m_port_o's width (one bit for one port): an empty slot shows its number's low bits.
constexpr unsigned bits_for(unsigned n) { return n <= 1 ? 0 : 1 + bits_for((n + 1) / 2); }  // ceil(log2 n)
constexpr unsigned kPortOutBits = kPorts > 1 ? bits_for(kPorts) : 1;
constexpr unsigned kPortOutMask = (1u << kPortOutBits) - 1;

// Word j of a per-port 32-bit field: Verilator gives one port's as an integer, more as an array.
template <class T>
std::uint32_t word(const T& v, unsigned j) {
  if constexpr (std::is_integral_v<T>) {
    return static_cast<std::uint32_t>(static_cast<std::uint64_t>(v) >> (32 * j));
  } else {
    return v[j];
  }
}
template <class T>
void set_word(T& v, unsigned j, std::uint32_t x) {
  if constexpr (std::is_integral_v<T>) {
    const std::uint64_t mask = std::uint64_t{0xFFFFFFFF} << (32 * j);
    v = static_cast<T>((static_cast<std::uint64_t>(v) & ~mask) | ((std::uint64_t{x} << (32 * j)) & mask));
  } else {
    v[j] = x;
  }
}

// Field j of width w in a packed per-port port that Verilator gives as one integer (w * kPorts <= 64).
template <class T>
void set_field(T& packed, unsigned j, unsigned w, std::uint64_t v) {
  const std::uint64_t mask = ((std::uint64_t{1} << w) - 1) << (j * w);
  packed = static_cast<T>((static_cast<std::uint64_t>(packed) & ~mask) | ((v << (j * w)) & mask));
}
template <class T>
std::uint64_t get_field(const T& packed, unsigned j, unsigned w) {
  return (static_cast<std::uint64_t>(packed) >> (j * w)) & ((std::uint64_t{1} << w) - 1);
}

struct PortStream {
  const FrameProfile* profile = &nf::ref::kFogProfile;
  std::vector<InByte> bytes;
  std::size_t next = 0;
  double busy = 0.0;
  std::vector<std::uint32_t> frame_times;  // m_time_o of each frame's first byte
};

class EngineBench {
 public:
  EngineBench(const nf::tb::Options& opt, int argc, char** argv)
      : tb_(opt, argc, argv), sb_("nf_frame_engine", opt.inject_mismatch), rng_(opt.seed), model_(kPorts) {
    for (const char* p : {"good_frame", "checksum_error", "line_error", "gap", "ring_full_stall", "all_ports_busy",
                          "port_idle", "frame_len_64", "truth_segment", "invalid_profile_recovered", "skip_64"}) {
      sb_.declare(p);
    }
    if (kPorts > 1) sb_.declare("interleaved_frames");  // two ports' frames at once
    for (unsigned j = 0; j < kPorts; ++j) {
      sb_.declare("frame_on_port" + std::to_string(j));
      const std::string i = "[" + std::to_string(j) + "]";
      names_[j] = {"cnt_good_o" + i, "cnt_checksum_o" + i, "cnt_skipped_o" + i, "cnt_overrun_o" + i,
                   "cnt_line_err_o" + i};
    }
  }

  // A segment: every port's profile, stream and rate; run until every port's bytes are taken and
  // the engine is idle; then the truth per port.
  void run(std::array<PortStream, kPorts>& ps) {
    tb_.reset();
    model_.reset();
    std::vector<FrameAsmConfig> cfg(kPorts);
    for (unsigned j = 0; j < kPorts; ++j) cfg[j] = FrameAsmConfig::from(*ps[j].profile);
    drive_profiles(cfg);
    sb_.cover("all_ports_busy", std::all_of(ps.begin(), ps.end(), [](const PortStream& p) { return p.busy == 1.0; }));
    sb_.cover("port_idle", std::any_of(ps.begin(), ps.end(), [](const PortStream& p) { return p.bytes.empty(); }));
    std::vector<FrameAsmInput> in(kPorts);
    std::uint64_t idle = 0;
    while (idle < kSlots * (3 * 64 + 10)) {
      bool pending = false;
      for (unsigned j = 0; j < kPorts; ++j) {
        PortStream& p = ps[j];
        in[j] = FrameAsmInput{};
        if (p.next < p.bytes.size()) {
          pending = true;
          if (rng_.chance(p.busy)) {
            const InByte& b = p.bytes[p.next];
            in[j] = FrameAsmInput{true, b.data, b.time, b.err, b.gap};
          }
        }
      }
      const FrameEngineOutput before = model_.output();
      cycle(in, cfg, ps);
      for (unsigned j = 0; j < kPorts; ++j) {
        if (in[j].valid && before.ready[j]) ++ps[j].next;  // taken (only in its slot)
      }
      idle = pending ? 0 : idle + 1;
    }
    for (unsigned j = 0; j < kPorts; ++j) truth(j, ps[j]);
  }

  nf::tb::Rng& rng() { return rng_; }
  std::uint64_t bytes() const { return bytes_; }
  // The register map's reset profile (frame_len 0, not valid: no frame can end, so on a ring of
  // sync bytes the scanner runs k through its 6-bit wrap again and again) on every port, then the
  // short profile written without a reset: frames must come out of every port. The RTL alone, as
  // in tb_frame_asm: the model's contract keeps the profile valid and constant while bytes come in.
  void recovers_after_an_invalid_profile() {
    tb_.reset();
    auto& d = tb_.dut();
    const FrameAsmConfig good = FrameAsmConfig::from(nf::tb::frames::kShortProfile);  // 81 81: a frame
    FrameAsmConfig reset_value = good;
    reset_value.frame_len = 0;
    auto clock = [&](bool valid) {
      for (unsigned j = 0; j < kPorts; ++j) {
        set_field(d.s_valid_i, j, 1, valid);
        set_field(d.s_data_i, j, 8, 0x81);
        set_field(d.s_err_i, j, 1, 0);
        set_field(d.s_gap_i, j, 1, 0);
        set_word(d.s_time_i, j, 0);
      }
      tb_.tick();
    };
    drive_profiles(std::vector<FrameAsmConfig>(kPorts, reset_value));
    std::uint64_t ready_seen = 0;  // s_ready_o over the last slots: every ring full
    for (int i = 0; i < 6000; ++i) {
      clock(true);
      if (i >= 6000 - 2 * static_cast<int>(kSlots)) ready_seen |= static_cast<std::uint64_t>(d.s_ready_o);
    }
    const std::int64_t stalled = ready_seen == 0 ? 1 : 0;
    std::array<std::int64_t, kPorts> before{};
    for (unsigned j = 0; j < kPorts; ++j) before[j] = word(d.cnt_good_o, j);
    drive_profiles(std::vector<FrameAsmConfig>(kPorts, good));
    for (int i = 0; i < 60; ++i) clock(false);
    for (int i = 0; i < 6000; ++i) clock(i % 12 < 6);
    std::int64_t least = -1;
    for (unsigned j = 0; j < kPorts; ++j) {
      const std::int64_t found = static_cast<std::int64_t>(word(d.cnt_good_o, j)) - before[j];
      least = least < 0 || found < least ? found : least;
    }
    sb_.check(tb_.cycle(), 0,
              [&] { return "fewest frames on a port after the reset profile: " + std::to_string(least); },
              {{"rings_full_under_reset_profile", stalled, 1}, {"recovered", least >= 100, 1}});
    sb_.cover("invalid_profile_recovered", least >= 100);
  }

  const FrameEngine& model() const { return model_; }
  // A count the model (which the RTL matched every clock) must have reached.
  void expect_at_least(const std::string& what, std::int64_t got, std::int64_t least) {
    sb_.check(tb_.cycle(), 0,
              [&] { return what + " >= " + std::to_string(least) + " (got " + std::to_string(got) + ")"; },
              {{what.c_str(), got >= least, 1}});
  }

  int finish() {
    std::cout << "tb_frame_engine: " << tb_.cycle() << " cycles, " << bytes_ << " bytes in, " << frames_total_
              << " frames out, " << static_cast<std::uint64_t>(tb_.cycles_per_second()) << " cycles/s\n";
    return sb_.verdict(std::cout);
  }

 private:
  void drive_profiles(const std::vector<FrameAsmConfig>& cfg) {
    auto& d = tb_.dut();
    for (unsigned j = 0; j < kPorts; ++j) {
      set_word(d.cfg_sync_i, j, cfg[j].sync);
      set_field(d.cfg_sync_len_i, j, 3, cfg[j].sync_len);
      set_field(d.cfg_frame_len_i, j, 7, cfg[j].frame_len);
      set_field(d.cfg_checksum_i, j, 3, cfg[j].checksum);
      set_field(d.cfg_checksum_from_i, j, 6, cfg[j].checksum_from);
    }
  }

  void cycle(const std::vector<FrameAsmInput>& in, const std::vector<FrameAsmConfig>& cfg,
             std::array<PortStream, kPorts>& ps) {
    auto& d = tb_.dut();
    for (unsigned j = 0; j < kPorts; ++j) {
      set_field(d.s_valid_i, j, 1, in[j].valid);
      set_field(d.s_data_i, j, 8, in[j].data);
      set_field(d.s_err_i, j, 1, in[j].err);
      set_field(d.s_gap_i, j, 1, in[j].gap);
      set_word(d.s_time_i, j, in[j].time);
    }
    const FrameEngineOutput before = model_.output();
    const unsigned slot = model_.slot();
    if (slot < kPorts && in[slot].valid && !before.ready[slot]) sb_.cover("ring_full_stall");
    const std::uint64_t cyc = tb_.cycle();
    tb_.tick();
    const FrameEngineOutput& o = model_.tick(in, cfg);
    std::uint64_t ready_model = 0;
    for (unsigned j = 0; j < kPorts; ++j) ready_model |= std::uint64_t{o.ready[j]} << j;
    const auto describe = [&] {
      std::ostringstream os;
      os << "slot " << slot << ":";
      for (unsigned j = 0; j < kPorts; ++j)
        os << " [" << j << " " << ps[j].profile->name << " v" << in[j].valid << " d" << int(in[j].data) << " e"
           << in[j].err << " g" << in[j].gap << "]";
      return os.str();
    };
    sb_.check(cyc, frames_total_, describe,
              {{"s_ready_o", d.s_ready_o, static_cast<std::int64_t>(ready_model)},
               {"m_valid_o", d.m_valid_o, o.valid},
               {"m_port_o", d.m_port_o, o.port & kPortOutMask},
               {"m_data_o", d.m_data_o, o.data},
               {"m_first_o", d.m_first_o, o.first},
               {"m_last_o", d.m_last_o, o.last},
               {"m_time_o", d.m_time_o, o.time}});
    for (unsigned j = 0; j < kPorts; ++j) {
      const auto& c = o.counters[j];
      const auto& b = before.counters[j];
      sb_.check(cyc, frames_total_, describe,
                {{names_[j][0].c_str(), word(d.cnt_good_o, j), c.good},
                 {names_[j][1].c_str(), word(d.cnt_checksum_o, j), c.checksum_errors},
                 {names_[j][2].c_str(), word(d.cnt_skipped_o, j), c.skipped},
                 {names_[j][3].c_str(), word(d.cnt_overrun_o, j), c.overruns},
                 {names_[j][4].c_str(), word(d.cnt_line_err_o, j), c.line_errors}});
      sb_.cover("checksum_error", c.checksum_errors != b.checksum_errors);
      sb_.cover("line_error", c.line_errors != b.line_errors);
      sb_.cover("gap", c.overruns != b.overruns);
      sb_.cover("skip_64", c.skipped - b.skipped == 64);  // a line error at k = 63
    }
    if (o.valid) {
      PortStream& p = ps[o.port];
      if (o.first) {
        p.frame_times.push_back(o.time);
        if (open_frames_ > 0) sb_.cover("interleaved_frames");
        ++open_frames_;
      }
      if (o.last) {
        sb_.cover("good_frame");
        sb_.cover("frame_on_port" + std::to_string(o.port));
        sb_.cover("frame_len_64", p.profile->frame_len == 64);
        --open_frames_;
        ++frames_total_;
      }
    }
  }

  void truth(unsigned j, const PortStream& p) {
    const auto scan = nf::ref::serial::scan_frames(p.bytes, *p.profile);
    const auto& a = model_.port(j).output();
    std::int64_t time_ok = p.frame_times.size() == scan.frames.size();
    for (std::size_t i = 0; time_ok && i < p.frame_times.size(); ++i)
      time_ok = p.frame_times[i] == p.bytes[scan.frames[i]].time;
    sb_.check(tb_.cycle(), 0,
              [&] { return "segment, port " + std::to_string(j) + " on " + p.profile->name + ": model vs frame_scan"; },
              {{"truth.taken", static_cast<std::int64_t>(p.next), static_cast<std::int64_t>(p.bytes.size())},
               {"truth.good", a.good, static_cast<std::int64_t>(scan.frames.size())},
               {"truth.checksum_errors", a.checksum_errors, scan.checksum_errors},
               {"truth.skipped", a.skipped, scan.skipped},
               {"truth.held", model_.port(j).held(), static_cast<std::int64_t>(scan.held)},
               {"truth.frame_times", time_ok, 1}});
    sb_.cover("truth_segment");
    bytes_ += p.bytes.size();
  }

  nf::tb::Testbench<Vnf_frame_engine> tb_;
  nf::tb::Scoreboard sb_;
  nf::tb::Rng rng_;
  FrameEngine model_;
  std::array<std::array<std::string, 5>, kPorts> names_;  // the counters' names in a mismatch report
  std::uint64_t frames_total_ = 0, bytes_ = 0;
  int open_frames_ = 0;
};

}  // namespace

int main(int argc, char** argv) {
  const nf::tb::Options opt = nf::tb::parse_options(argc, argv, "tb_frame_engine");
  EngineBench b(opt, argc, argv);
  auto& rng = b.rng();
  const std::uint64_t target = opt.samples != 0 ? opt.samples : 600'000;
  // Every profile on every port at full rate first; then each port a profile and a rate of its own.
  for (const FrameProfile* p : kProfiles) {
    std::array<PortStream, kPorts> ps;
    for (auto& s : ps) {
      s.profile = p;
      s.bytes = nf::tb::frames::stream(*p, 30, rng);
      s.busy = 1.0;
    }
    b.run(ps);
  }
  while (b.bytes() < target) {
    std::array<PortStream, kPorts> ps;
    for (auto& s : ps) {
      s.profile = kProfiles[rng.range(0, std::size(kProfiles) - 1)];
      if (rng.chance(0.15)) continue;  // an idle port
      s.bytes = nf::tb::frames::stream(*s.profile, static_cast<std::size_t>(rng.range(20, 200)), rng);
      s.busy = rng.chance(0.4) ? 1.0 : 0.05 + 0.95 * rng.uniform();
    }
    b.run(ps);
  }
  // A line error at the last byte of a 64-byte candidate (the CRC-32 profile): 64 bytes skipped
  // at once, on every port.
  {
    const FrameProfile& p = nf::tb::frames::kCrc32Profile;
    std::array<PortStream, kPorts> ps;
    for (auto& s : ps) {
      s.profile = &p;
      s.busy = 1.0;
      std::uint32_t t = 0;
      for (int f = 0; f < 10; ++f) {
        for (std::size_t k = 0; k < p.frame_len; ++k) {
          const std::uint8_t d = k < p.sync_len ? p.sync[k] : static_cast<std::uint8_t>(rng.next());
          s.bytes.push_back(InByte{d, k + 1 == p.frame_len, false, t += 9});
        }
      }
    }
    b.run(ps);
  }
  // The counters through bit 16 on every port, at a byte a slot on the 2-byte profile, as
  // tb_frame_asm does (bits 31:17 need 2^17 events and more of one kind): 66000 good frames (81 81),
  // 66000 candidates with a wrong checksum (81 00), 66000 bytes with a line error and the gap bit.
  const auto burst = [&](std::initializer_list<std::uint8_t> pattern, bool err_gap) {
    std::array<PortStream, kPorts> ps;
    for (auto& s : ps) {
      s.profile = &nf::tb::frames::kShortProfile;
      s.busy = 1.0;
      s.bytes = nf::tb::frames::repeated(66000, pattern, err_gap, err_gap);
    }
    b.run(ps);
  };
  burst({0x81, 0x81}, false);
  for (unsigned j = 0; j < kPorts; ++j) b.expect_at_least("burst.cnt_good_o", b.model().port(j).output().good, 1 << 16);
  burst({0x81, 0x00}, false);
  for (unsigned j = 0; j < kPorts; ++j)
    b.expect_at_least("burst.cnt_checksum_o", b.model().port(j).output().checksum_errors, 1 << 16);
  burst({0x81}, true);
  for (unsigned j = 0; j < kPorts; ++j) {
    const auto& o = b.model().port(j).output();
    b.expect_at_least("burst.cnt_overrun_o", o.overruns, 1 << 16);
    b.expect_at_least("burst.cnt_line_err_o", o.line_errors, 1 << 16);
    b.expect_at_least("burst.cnt_skipped_o", o.skipped, 1 << 16);
  }
  b.recovers_after_an_invalid_profile();
  return b.finish();
}
