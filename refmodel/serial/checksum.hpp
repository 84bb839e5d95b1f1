#pragma once
// The checksum kinds a frame profile can name (DESIGN.md "Serial protocols"), bit-exact as the
// frame assembler computes them. One definition for the refmodel, the HLS kernel's test, the
// firmware decoders and the sensor encoders of sim/.

#include <cstddef>
#include <cstdint>

namespace nf::ref {

enum class ChecksumKind : std::uint8_t {
  Sum256 = 0,      // sum of the bytes mod 256, one byte
  Sum255 = 1,      // sum of the bytes mod 255, one byte (0..254)
  Xor8 = 2,        // XOR of the bytes, one byte
  Crc16Ccitt = 3,  // CRC-16/CCITT-FALSE: poly 0x1021, init 0xFFFF, no reflection, no final XOR; 2 bytes BE
  Crc32Mpeg2 = 4,  // CRC-32/MPEG-2: poly 0x04C11DB7, init 0xFFFFFFFF, no reflection, no final XOR; 4 bytes BE
};

// Bytes the checksum occupies at the end of the frame.
constexpr std::size_t checksum_size(ChecksumKind k) {
  switch (k) {
    case ChecksumKind::Crc16Ccitt: return 2;
    case ChecksumKind::Crc32Mpeg2: return 4;
    default: return 1;
  }
}

// Running checksum state: feed bytes one at a time (the way the hardware sees them).
class Checksum {
 public:
  explicit constexpr Checksum(ChecksumKind kind) : kind_(kind), state_(initial(kind)) {}

  constexpr void add(std::uint8_t b) {
    switch (kind_) {
      case ChecksumKind::Sum256: state_ = (state_ + b) & 0xFFu; break;
      case ChecksumKind::Sum255: state_ = (state_ + b) % 255u; break;
      case ChecksumKind::Xor8: state_ ^= b; break;
      case ChecksumKind::Crc16Ccitt:
        state_ ^= static_cast<std::uint32_t>(b) << 8;
        for (int i = 0; i < 8; ++i) state_ = ((state_ & 0x8000u) ? (state_ << 1) ^ 0x1021u : state_ << 1) & 0xFFFFu;
        break;
      case ChecksumKind::Crc32Mpeg2:
        state_ ^= static_cast<std::uint32_t>(b) << 24;
        for (int i = 0; i < 8; ++i) state_ = (state_ & 0x80000000u) ? (state_ << 1) ^ 0x04C11DB7u : state_ << 1;
        break;
    }
  }
  constexpr std::uint32_t value() const { return state_; }
  constexpr ChecksumKind kind() const { return kind_; }

 private:
  static constexpr std::uint32_t initial(ChecksumKind k) {
    return k == ChecksumKind::Crc16Ccitt ? 0xFFFFu : k == ChecksumKind::Crc32Mpeg2 ? 0xFFFFFFFFu : 0u;
  }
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
