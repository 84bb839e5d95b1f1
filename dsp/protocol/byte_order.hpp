#pragma once
// Little- and big-endian field reads from a frame buffer. Callers check the frame length first
// (the decoders do, once, against the profile), so these take a pointer to the field.

#include <cstdint>

namespace nf::dsp::protocol {

inline std::uint32_t read_u16_le(const std::uint8_t* p) { return static_cast<std::uint32_t>(p[0] | (p[1] << 8)); }
inline std::int32_t read_i16_le(const std::uint8_t* p) { return static_cast<std::int16_t>(read_u16_le(p)); }
inline std::uint32_t read_u32_le(const std::uint8_t* p) {
  return static_cast<std::uint32_t>(p[0]) | (static_cast<std::uint32_t>(p[1]) << 8) |
         (static_cast<std::uint32_t>(p[2]) << 16) | (static_cast<std::uint32_t>(p[3]) << 24);
}
inline std::int32_t read_i32_le(const std::uint8_t* p) { return static_cast<std::int32_t>(read_u32_le(p)); }

inline std::uint32_t read_u16_be(const std::uint8_t* p) { return static_cast<std::uint32_t>((p[0] << 8) | p[1]); }
inline std::int32_t read_i16_be(const std::uint8_t* p) { return static_cast<std::int16_t>(read_u16_be(p)); }
inline std::uint32_t read_u24_be(const std::uint8_t* p) {
  return (static_cast<std::uint32_t>(p[0]) << 16) | (static_cast<std::uint32_t>(p[1]) << 8) | p[2];
}

}  // namespace nf::dsp::protocol
