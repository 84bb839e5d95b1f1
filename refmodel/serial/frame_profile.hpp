#pragma once
// Frame profiles: how a port's binary frames look (DESIGN.md "Serial protocols"). Profiles are
// data: the frame assembler (refmodel, HLS, RTL through its registers) is configured with one,
// the firmware decoders check against the same one, and sim/ encodes frames with it.

#include <array>
#include <cstddef>
#include <cstdint>

#include "refmodel/serial/checksum.hpp"

namespace nf::ref {

struct FrameProfile {
  const char* name;
  std::array<std::uint8_t, 4> sync;  // header bytes, first sync_len used
  std::uint8_t sync_len;             // 1..4
  std::uint8_t frame_len;            // whole frame: header, payload and checksum, bytes
  ChecksumKind checksum;
  std::uint8_t checksum_from;  // first byte covered by the checksum (0 = the first header byte)
  std::uint32_t baud;          // line rate, 8 data bits, no parity, 1 stop bit
};

inline constexpr std::size_t kMaxFrameLen = 64;

// FOG, 921600 8N1, 1000 frames/s: EB 90 | rate i32 LE (1e-6 deg/s) | T1 T2 Tc i16 LE (0.01 C) |
// status u8 | aux u32 LE | counter u8 | (sum of bytes 0..17) mod 255.
inline constexpr FrameProfile kFogProfile{"fog", {0xEB, 0x90, 0, 0}, 2, 19, ChecksumKind::Sum255, 0, 921600};

// Inclinometer, 115200 8N1, 50 frames/s: 55 AA | X u24 BE | Y u24 BE | T i16 BE (0.01 C) | status u8 |
// XOR of bytes 0..10.
inline constexpr FrameProfile kInclinometerProfile{"inclinometer", {0x55, 0xAA, 0, 0}, 2, 12, ChecksumKind::Xor8, 0,
                                                   115200};

// A profile the hardware can hold: 1..4 sync bytes, room for the checksum, at most kMaxFrameLen.
constexpr bool profile_is_valid(const FrameProfile& p) {
  return p.sync_len >= 1 && p.sync_len <= 4 && p.frame_len <= kMaxFrameLen &&
         p.frame_len >= p.sync_len + checksum_size(p.checksum) &&
         p.checksum_from < p.frame_len - checksum_size(p.checksum);
}

static_assert(profile_is_valid(kFogProfile) && profile_is_valid(kInclinometerProfile));

}  // namespace nf::ref
