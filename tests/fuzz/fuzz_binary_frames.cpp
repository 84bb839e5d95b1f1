// libFuzzer target: the FOG and inclinometer frame decoders on arbitrary bytes. They must refuse
// or decode without reading outside the buffer (ASan), and what they accept must be in range.

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "dsp/protocol/fog_frame.hpp"
#include "dsp/protocol/inclinometer_frame.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  // An exact-size heap copy, so ASan sees any read past the end.
  const std::vector<std::uint8_t> buf(data, data + size);
  const std::uint8_t* p = buf.empty() ? nullptr : buf.data();
  if (auto f = nf::dsp::protocol::decode_fog_frame(p, size)) {
    if (size != 19 || !std::isfinite(f->rate_radps)) __builtin_trap();
  }
  if (auto f = nf::dsp::protocol::decode_inclinometer_frame(p, size)) {
    if (size != 12 || !(std::abs(f->pitch_rad) <= 1.5708) || !(std::abs(f->roll_rad) <= 1.5708)) __builtin_trap();
  }
  nf::dsp::protocol::FogCounterTracker t;
  for (std::size_t i = 0; i < size; ++i) t.observe(buf[i]);
  if (t.frames() != size) __builtin_trap();
  return 0;
}
