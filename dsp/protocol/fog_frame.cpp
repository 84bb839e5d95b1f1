#include "dsp/protocol/fog_frame.hpp"

#include "dsp/math/units.hpp"
#include "dsp/protocol/binary_frame.hpp"
#include "dsp/protocol/byte_order.hpp"

namespace nf::dsp::protocol {

Expected<FogFrame> decode_fog_frame(const std::uint8_t* frame, std::size_t n) {
  if (auto e = check_binary_frame(ref::kFogProfile, frame, n)) return *e;
  FogFrame f;
  f.rate_radps = deg_to_rad(read_i32_le(frame + 2) * 1e-6);
  f.t1_c = read_i16_le(frame + 6) * 0.01;
  f.t2_c = read_i16_le(frame + 8) * 0.01;
  f.t_circuit_c = read_i16_le(frame + 10) * 0.01;
  f.status = frame[12];
  f.aux = read_u32_le(frame + 13);
  f.counter = frame[17];
  return f;
}

unsigned FogCounterTracker::observe(std::uint8_t counter) {
  ++frames_;
  if (!seen_) {
    seen_ = true;
    last_ = counter;
    return 0;
  }
  const auto gap = static_cast<std::uint8_t>(counter - last_ - 1);
  last_ = counter;
  if (gap > 127) {  // repeated or reordered counter, or a gap too long to count
    ++resyncs_;
    return 0;
  }
  lost_ += gap;
  return gap;
}

}  // namespace nf::dsp::protocol
