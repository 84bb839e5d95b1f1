// C-simulation test of the frame_engine HLS kernel: every call (one clock) against the refmodel
// nf::ref::serial::FrameEngine, every output (ready per port, the shared stream, the 30 counters),
// on six ports with a profile, a stream (testbench/serial/frame_streams.hpp) and a rate each, some
// idle. Exit status 0 means the kernel matched and frames came out of every port.
// Seed: NF_SEED or --seed; bytes: --samples N (default 300000).

#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include "frame_engine.hpp"
#include "refmodel/serial/frame_engine.hpp"
#include "testbench/common/options.hpp"
#include "testbench/common/rng.hpp"
#include "testbench/serial/frame_streams.hpp"

namespace {
using nf::hls::serial::kFrameEnginePorts;
using nf::ref::FrameProfile;
using nf::tb::frames::InByte;
using nf::tb::frames::kProfiles;

// The first field that differs, or an empty string.
std::string compare(const nf::hls::serial::FrameEngineOut& m, const nf::ref::serial::FrameEngineOutput& o) {
  if (m.valid != o.valid) return "valid";
  if (m.port.to_uint() != o.port) return "port";
  if (m.data.to_uint() != o.data) return "data";
  if (m.first != o.first || m.last != o.last) return "first/last";
  if (m.time.to_uint() != o.time) return "time";
  for (unsigned j = 0; j < kFrameEnginePorts; ++j) {
    const auto& a = m.counters[j];
    const auto& b = o.counters[j];
    const std::string at = " of port " + std::to_string(j);
    if (m.ready[j] != o.ready[j]) return "ready" + at;
    if (a.good.to_uint() != b.good || a.checksum_errors.to_uint() != b.checksum_errors) return "good/checksum" + at;
    if (a.skipped.to_uint() != b.skipped) return "skipped" + at;
    if (a.overruns.to_uint() != b.overruns || a.line_errors.to_uint() != b.line_errors) return "overrun/line" + at;
  }
  return "";
}
}  // namespace

int main(int argc, char** argv) {
  const nf::tb::Options opt = nf::tb::parse_options(argc, argv, "hls_csim_frame_engine");
  const std::uint64_t target = opt.samples != 0 ? opt.samples : 300000;
  nf::tb::Rng rng(opt.seed);
  nf::ref::serial::FrameEngine model(kFrameEnginePorts);
  std::uint64_t calls = 0, mismatches = 0, bytes = 0;
  std::vector<std::uint64_t> frames(kFrameEnginePorts, 0);
  // The kernel has no reset: one run of segments, each port taking a new profile only after its
  // last segment's bytes are all taken and scanned (the profile is constant while bytes come in).
  std::vector<nf::ref::serial::FrameAsmConfig> cfg(kFrameEnginePorts);
  std::vector<nf::ref::serial::FrameAsmInput> in(kFrameEnginePorts);
  nf::hls::serial::FrameEngineIn s{};
  nf::hls::serial::FrameEngineProfiles regs{};
  while (bytes < target) {
    std::vector<std::vector<InByte>> streams(kFrameEnginePorts);
    std::vector<std::size_t> next(kFrameEnginePorts, 0);
    std::vector<double> busy(kFrameEnginePorts, 0.0);
    for (unsigned j = 0; j < kFrameEnginePorts; ++j) {
      const FrameProfile& p = *kProfiles[rng.range(0, std::size(kProfiles) - 1)];
      cfg[j] = nf::ref::serial::FrameAsmConfig::from(p);
      regs.port[j] = nf::hls::serial::FrameProfileRegs{cfg[j].sync, cfg[j].sync_len, cfg[j].frame_len, cfg[j].checksum,
                                                       cfg[j].checksum_from};
      if (!rng.chance(0.15)) streams[j] = nf::tb::frames::stream(p, static_cast<std::size_t>(rng.range(10, 100)), rng);
      busy[j] = rng.chance(0.5) ? 1.0 : 0.05 + 0.95 * rng.uniform();
    }
    unsigned quiet = 0;
    while (quiet < kFrameEnginePorts * 300) {
      bool pending = false;
      for (unsigned j = 0; j < kFrameEnginePorts; ++j) {
        in[j] = {};
        if (next[j] < streams[j].size()) {
          pending = true;
          if (rng.chance(busy[j])) {
            const InByte& b = streams[j][next[j]];
            in[j] = {true, b.data, b.time, b.err, b.gap};
          }
        }
        s.port[j] = nf::hls::serial::FrameAsmIn{in[j].valid, in[j].data, in[j].time, in[j].err, in[j].gap};
      }
      const std::vector<bool> ready = model.output().ready;
      nf::hls::serial::FrameEngineOut m{};
      frame_engine(s, regs, m);
      const auto& o = model.tick(in, cfg);
      for (unsigned j = 0; j < kFrameEnginePorts; ++j) {
        if (in[j].valid && ready[j]) ++next[j];
      }
      ++calls;
      if (o.valid && o.last) ++frames[o.port];
      const std::string diff = compare(m, o);
      if (!diff.empty() && mismatches++ == 0)
        std::printf("FAIL: first mismatch at call %llu: %s\n", static_cast<unsigned long long>(calls), diff.c_str());
      quiet = pending ? 0 : quiet + 1;
    }
    for (const auto& st : streams) bytes += st.size();
  }
  std::uint64_t least = frames[0];
  for (const auto f : frames) least = f < least ? f : least;
  std::printf("hls frame_engine csim: %llu calls, %llu bytes, %llu mismatches, fewest frames on a port %llu\n",
              static_cast<unsigned long long>(calls), static_cast<unsigned long long>(bytes),
              static_cast<unsigned long long>(mismatches), static_cast<unsigned long long>(least));
  if (mismatches != 0 || least == 0) return 1;
  std::printf("PASS\n");
  return 0;
}
