#pragma once
// The FOG's 19-byte frame (DESIGN.md "Serial protocols", refmodel kFogProfile) and the tracking of
// its frame counter, so that frames lost on the line are counted rather than silently missing.

#include <cstddef>
#include <cstdint>

#include "dsp/common/expected.hpp"

namespace nf::dsp::protocol {

struct FogFrame {
  double rate_radps = 0.0;                           // raw LSB 1e-6 deg/s
  double t1_c = 0.0, t2_c = 0.0, t_circuit_c = 0.0;  // raw LSB 0.01 C
  std::uint8_t status = 0;
  std::uint32_t aux = 0;
  std::uint8_t counter = 0;

  static constexpr std::uint8_t kLightSourceOk = 1u << 0;
  static constexpr std::uint8_t kLoopLocked = 1u << 1;
  static constexpr std::uint8_t kSelfTestOk = 1u << 2;
  // The gyro says its rate can be used: light source on, loop locked, self-test passed.
  bool healthy() const { return (status & 0x07u) == 0x07u; }
};

// Refuses a frame of the wrong length ("length"), a wrong header ("header") or checksum ("checksum").
Expected<FogFrame> decode_fog_frame(const std::uint8_t* frame, std::size_t n);

// Counts frames lost between good frames from the 8-bit counter (wrapping 255 -> 0). A gap of
// more than 127 cannot be told from a counter that went backwards; both count as a resync.
class FogCounterTracker {
 public:
  // Returns the frames missing before this one (0 when it follows on).
  unsigned observe(std::uint8_t counter);
  unsigned long lost() const { return lost_; }
  unsigned long resyncs() const { return resyncs_; }
  unsigned long frames() const { return frames_; }

 private:
  bool seen_ = false;
  std::uint8_t last_ = 0;
  unsigned long lost_ = 0, resyncs_ = 0, frames_ = 0;
};

}  // namespace nf::dsp::protocol
