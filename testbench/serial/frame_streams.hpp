#pragma once
// The frame assembler testbenches' streams (tb_frame_asm, tb_frame_engine): test profiles of every
// checksum kind beside the FOG's and the inclinometer's, and random byte streams of good,
// corrupted and false frames, junk, line errors and gaps.

#include <cstdint>
#include <initializer_list>
#include <vector>

#include "refmodel/serial/frame_profile.hpp"
#include "sim/sensor_frames.hpp"
#include "testbench/common/rng.hpp"

namespace nf::tb::frames {

using nf::ref::ChecksumKind;
using nf::ref::FrameProfile;

constexpr FrameProfile kCrc16Profile{"crc16", {0xA5, 0x5A, 0xC3, 0}, 3, 24, ChecksumKind::Crc16Ccitt, 3, 921600};
constexpr FrameProfile kCrc32Profile{"crc32", {0x7E, 0x81, 0x7E, 0x42}, 4, 64, ChecksumKind::Crc32Mpeg2, 0, 921600};
constexpr FrameProfile kSum256Profile{"sum256", {0x24, 0, 0, 0}, 1, 8, ChecksumKind::Sum256, 1, 921600};
constexpr FrameProfile kRepeatProfile{"repeat", {0xAA, 0xAA, 0xAB, 0}, 3, 10, ChecksumKind::Xor8, 0, 921600};
constexpr FrameProfile kShortProfile{"short", {0x81, 0, 0, 0}, 1, 2, ChecksumKind::Sum255, 0, 921600};
// The checksum starting late (byte 60 of 63: cfg_checksum_from_i bits 5:2, cfg_frame_len_i bits 5:0)
// and a fourth sync byte 0xBD (cfg_sync_i bits 31:24 but the two the CRC-32 profile's 0x42 sets): the
// profile registers' bits the other profiles leave at 0.
constexpr FrameProfile kLateSumProfile{"late_sum", {0x3C, 0xA5, 0x5A, 0xBD}, 4, 63, ChecksumKind::Crc16Ccitt, 60,
                                       921600};
static_assert(nf::ref::profile_is_valid(kLateSumProfile));
const FrameProfile* const kProfiles[] = {&nf::ref::kFogProfile, &nf::ref::kInclinometerProfile,
                                         &kCrc16Profile,        &kCrc32Profile,
                                         &kSum256Profile,       &kRepeatProfile,
                                         &kShortProfile,        &kLateSumProfile};

// A byte offered to the assembler (the receive FIFO's word).
struct InByte {
  std::uint8_t data = 0;
  bool err = false, gap = false;
  std::uint32_t time = 0;
};

// `frames` sealed frames of profile p, with corruption, false headers, junk, line errors and gaps
// at random rates (drawn once per stream).
inline std::vector<InByte> stream(const FrameProfile& p, std::size_t frames, nf::tb::Rng& rng) {
  std::vector<InByte> s;
  std::uint32_t t = static_cast<std::uint32_t>(rng.next());
  auto push = [&](std::uint8_t d) {
    s.push_back(InByte{d, false, false, t += static_cast<std::uint32_t>(rng.range(1, 90))});
  };
  const double p_corrupt = rng.uniform() * 0.3, p_false = rng.uniform() * 0.3, p_junk = rng.uniform() * 0.3;
  const double p_err = rng.uniform() * 0.1, p_gap = rng.uniform() * 0.1;
  for (std::size_t f = 0; f < frames; ++f) {
    std::vector<std::uint8_t> fr(p.frame_len);
    for (auto& b : fr) b = static_cast<std::uint8_t>(rng.next());
    nf::sim::seal_frame(fr.data(), p);
    if (rng.chance(p_corrupt))
      fr[static_cast<std::size_t>(rng.range(0, fr.size() - 1))] ^= static_cast<std::uint8_t>(1u << rng.range(0, 7));
    if (rng.chance(p_false)) {
      for (std::size_t k = 0; k < p.sync_len; ++k) push(p.sync[k]);
      for (std::int64_t k = rng.range(0, p.frame_len - 1); k > 0; --k) push(static_cast<std::uint8_t>(rng.next()));
    }
    if (rng.chance(p_junk)) {
      for (std::int64_t k = rng.range(1, 20); k > 0; --k) push(static_cast<std::uint8_t>(rng.next()));
    }
    const std::size_t at = s.size();
    for (auto b : fr) push(b);
    if (rng.chance(p_err)) s[at + static_cast<std::size_t>(rng.range(0, fr.size() - 1))].err = true;
    if (rng.chance(p_gap)) s[at + static_cast<std::size_t>(rng.range(0, fr.size() - 1))].gap = true;
  }
  return s;
}

inline  // A stream of n repetitions of `pattern`, every byte with the given line-error and gap flags.
    std::vector<InByte>
    repeated(std::size_t n, std::initializer_list<std::uint8_t> pattern, bool err, bool gap) {
  std::vector<InByte> s;
  std::uint32_t t = 0;
  for (std::size_t i = 0; i < n; ++i) {
    for (const std::uint8_t d : pattern) s.push_back(InByte{d, err, gap, t += 9});
  }
  return s;
}

}  // namespace nf::tb::frames
