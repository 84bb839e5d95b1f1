// C-simulation test of the frame_asm HLS kernel: every call (one clock) against the refmodel
// nf::ref::serial::FrameAsm, every output, on byte streams of good, corrupted and false frames,
// junk, line errors and gaps, for the FOG's and the inclinometer's profiles and test profiles of
// every checksum kind, offered from every clock to sparse. Exit status 0 means the kernel matched.
// Seed: NF_SEED or --seed; bytes: --samples N (default 300000).

#include <cstdint>
#include <cstdio>
#include <vector>

#include "frame_asm.hpp"
#include "refmodel/serial/frame_asm.hpp"
#include "sim/sensor_frames.hpp"
#include "testbench/common/options.hpp"
#include "testbench/common/rng.hpp"

namespace {
using nf::ref::ChecksumKind;
using nf::ref::FrameProfile;
constexpr FrameProfile kCrc16Profile{"crc16", {0xA5, 0x5A, 0xC3, 0}, 3, 24, ChecksumKind::Crc16Ccitt, 3, 921600};
constexpr FrameProfile kCrc32Profile{"crc32", {0x7E, 0x81, 0x7E, 0x42}, 4, 64, ChecksumKind::Crc32Mpeg2, 0, 921600};
constexpr FrameProfile kSum256Profile{"sum256", {0x24, 0, 0, 0}, 1, 8, ChecksumKind::Sum256, 1, 921600};
const FrameProfile* const kProfiles[] = {&nf::ref::kFogProfile, &nf::ref::kInclinometerProfile, &kCrc16Profile,
                                         &kCrc32Profile, &kSum256Profile};
}  // namespace

int main(int argc, char** argv) {
  const nf::tb::Options opt = nf::tb::parse_options(argc, argv, "hls_csim_frame_asm");
  const std::uint64_t target = opt.samples != 0 ? opt.samples : 300000;
  nf::tb::Rng rng(opt.seed);
  nf::ref::serial::FrameAsm model;
  std::uint64_t calls = 0, mismatches = 0, bytes = 0, frames = 0;
  std::uint32_t t = 0;
  while (bytes < target) {
    const FrameProfile& p = *kProfiles[rng.range(0, std::size(kProfiles) - 1)];
    const auto cfg = nf::ref::serial::FrameAsmConfig::from(p);
    const nf::hls::serial::FrameProfileRegs regs{cfg.sync, cfg.sync_len, cfg.frame_len, cfg.checksum,
                                                 cfg.checksum_from};
    std::vector<nf::ref::serial::FrameAsmInput> in;
    for (int f = 0; f < 200; ++f) {
      std::vector<std::uint8_t> fr(p.frame_len);
      for (auto& x : fr) x = static_cast<std::uint8_t>(rng.next());
      nf::sim::seal_frame(fr.data(), p);
      if (rng.chance(0.1)) fr[static_cast<std::size_t>(rng.range(0, fr.size() - 1))] ^= 0x10;
      if (rng.chance(0.1)) {
        for (std::size_t j = 0; j < p.sync_len; ++j) fr.insert(fr.begin(), p.sync[p.sync_len - 1 - j]);
      }
      for (auto x : fr) {
        in.push_back(nf::ref::serial::FrameAsmInput{true, x, t += 13, rng.chance(0.003), rng.chance(0.003)});
      }
    }
    const double busy = rng.chance(0.5) ? 1.0 : rng.uniform();
    std::size_t next = 0;
    int quiet = 0;
    while (quiet < 300) {
      nf::ref::serial::FrameAsmInput x{};
      if (next < in.size() && rng.chance(busy)) x = in[next];
      if (x.valid && model.output().ready) ++next;
      const nf::hls::serial::FrameAsmIn s{x.valid, x.data, x.time, x.err, x.gap};
      nf::hls::serial::FrameAsmOut m{};
      frame_asm(s, regs, m);
      const auto& o = model.tick(x, cfg);
      ++calls;
      frames += (o.valid && o.last) ? 1 : 0;
      const bool same = m.ready == o.ready && m.valid == o.valid && m.data.to_uint() == o.data && m.first == o.first &&
                        m.last == o.last && m.time.to_uint() == o.time && m.good.to_uint() == o.good &&
                        m.checksum_errors.to_uint() == o.checksum_errors && m.skipped.to_uint() == o.skipped &&
                        m.overruns.to_uint() == o.overruns && m.line_errors.to_uint() == o.line_errors;
      if (!same && mismatches++ == 0) {
        std::printf(
            "FAIL: first mismatch at call %llu (profile %s): kernel ready %d valid %d data %u good %u skipped %u; "
            "model ready %d valid %d data %u good %u skipped %u\n",
            static_cast<unsigned long long>(calls), p.name, m.ready, m.valid, m.data.to_uint(), m.good.to_uint(),
            m.skipped.to_uint(), o.ready, o.valid, o.data, o.good, o.skipped);
      }
      quiet = next >= in.size() ? quiet + 1 : 0;
    }
    bytes += in.size();
  }
  std::printf("hls frame_asm csim: %llu calls, %llu bytes, %llu frames, %llu mismatches\n",
              static_cast<unsigned long long>(calls), static_cast<unsigned long long>(bytes),
              static_cast<unsigned long long>(frames), static_cast<unsigned long long>(mismatches));
  if (mismatches != 0 || frames == 0) return 1;
  std::printf("PASS\n");
  return 0;
}
