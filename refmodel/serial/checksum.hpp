#pragma once
// The checksum kinds a frame profile can name (DESIGN.md "Serial protocols"), bit-exact as the
// frame assembler computes them. One definition for the refmodel, the HLS kernel's test, the
// firmware decoders and the sensor encoders of sim/.

#include <cstddef>
#include <cstdint>

#include "refmodel/serial/generated/serial_consts.hpp"

namespace nf::ref {

// The codes (cfg_checksum_i), polynomials and initial values: refmodel/serial/serial_consts.json,
// which the RTL's nf_serial_pkg shares.
using SerialConsts = serial::Consts;
enum class ChecksumKind : std::uint8_t {
  Sum256 = SerialConsts::kChecksumSum256,          // sum of the bytes mod 256, one byte
  Sum255 = SerialConsts::kChecksumSum255,          // sum of the bytes mod 255, one byte (0..254)
  Xor8 = SerialConsts::kChecksumXor8,              // XOR of the bytes, one byte
  Crc16Ccitt = SerialConsts::kChecksumCrc16Ccitt,  // CRC-16/CCITT-FALSE: poly 0x1021, init 0xFFFF, no
                                                   // reflection, no final XOR; 2 bytes BE
  Crc32Mpeg2 = SerialConsts::kChecksumCrc32Mpeg2,  // CRC-32/MPEG-2: poly 0x04C11DB7, init 0xFFFFFFFF, no
                                                   // reflection, no final XOR; 4 bytes BE
};

// Bytes the checksum occupies at the end of the frame.
constexpr std::size_t checksum_size(ChecksumKind k) {
  switch (k) {
    case ChecksumKind::Crc16Ccitt: return 2;
    case ChecksumKind::Crc32Mpeg2: return 4;
    default: return 1;
  }
}

// The checksum register of each kind: its value before the first byte, and one byte's update
// (the way the hardware sees the bytes, one a clock). A kind outside the enum (5..7 in a register)
// starts at 0 and never changes.
constexpr std::uint32_t checksum_initial(ChecksumKind k) {
  return k == ChecksumKind::Crc16Ccitt   ? SerialConsts::kCrc16Init
         : k == ChecksumKind::Crc32Mpeg2 ? SerialConsts::kCrc32Init
                                         : 0u;
}

constexpr std::uint32_t checksum_update(ChecksumKind k, std::uint32_t state, std::uint8_t b) {
  switch (k) {
    case ChecksumKind::Sum256: return (state + b) & 0xFFu;
    case ChecksumKind::Sum255: return (state + b) % 255u;
    case ChecksumKind::Xor8: return state ^ b;
    case ChecksumKind::Crc16Ccitt:
      state ^= static_cast<std::uint32_t>(b) << 8;
      for (int i = 0; i < 8; ++i)
        state = ((state & 0x8000u) ? (state << 1) ^ SerialConsts::kCrc16Poly : state << 1) & 0xFFFFu;
      return state;
    case ChecksumKind::Crc32Mpeg2:
      state ^= static_cast<std::uint32_t>(b) << 24;
      for (int i = 0; i < 8; ++i) state = (state & 0x80000000u) ? (state << 1) ^ SerialConsts::kCrc32Poly : state << 1;
      return state;
  }
  return state;
}

// Running checksum state: feed bytes one at a time.
class Checksum {
 public:
  explicit constexpr Checksum(ChecksumKind kind) : kind_(kind), state_(checksum_initial(kind)) {}

  constexpr void add(std::uint8_t b) { state_ = checksum_update(kind_, state_, b); }
  constexpr std::uint32_t value() const { return state_; }
  constexpr ChecksumKind kind() const { return kind_; }

 private:
  ChecksumKind kind_;
  std::uint32_t state_;
};

constexpr std::uint32_t checksum_of(ChecksumKind kind, const std::uint8_t* data, std::size_t n) {
  Checksum c(kind);
  for (std::size_t i = 0; i < n; ++i) c.add(data[i]);
  return c.value();
}

// The checksum as transmitted: the last checksum_size(kind) bytes, big-endian for the CRCs.
constexpr std::uint32_t read_checksum(ChecksumKind kind, const std::uint8_t* at) {
  std::uint32_t v = 0;
  for (std::size_t i = 0; i < checksum_size(kind); ++i) v = (v << 8) | at[i];
  return v;
}

constexpr void write_checksum(ChecksumKind kind, std::uint32_t value, std::uint8_t* at) {
  const std::size_t n = checksum_size(kind);
  for (std::size_t i = 0; i < n; ++i) at[i] = static_cast<std::uint8_t>(value >> (8 * (n - 1 - i)));
}

}  // namespace nf::ref
