#include "dsp/protocol/binary_frame.hpp"

#include <string>

#include "dsp/protocol/text.hpp"

namespace nf::dsp::protocol {

std::optional<Error> check_binary_frame(const ref::FrameProfile& p, const std::uint8_t* frame, std::size_t n) {
  if (frame == nullptr || n != p.frame_len)
    return make_error("length", std::string(p.name) + " frame has " + std::to_string(frame ? n : 0) +
                                    " bytes, expected " + std::to_string(p.frame_len));
  for (std::size_t i = 0; i < p.sync_len; ++i)
    if (frame[i] != p.sync[i])
      return make_error("header", std::string(p.name) + " frame byte " + std::to_string(i) + " is " + hex2(frame[i]) +
                                      ", expected " + hex2(p.sync[i]));
  const std::size_t cs_at = p.frame_len - ref::checksum_size(p.checksum);
  const std::uint32_t computed = ref::checksum_of(p.checksum, frame + p.checksum_from, cs_at - p.checksum_from);
  const std::uint32_t received = ref::read_checksum(p.checksum, frame + cs_at);
  if (computed != received)
    return make_error("checksum", std::string(p.name) + " frame checksum is " +
                                      hex_n(received, ref::checksum_size(p.checksum)) + ", computed " +
                                      hex_n(computed, ref::checksum_size(p.checksum)));
  return std::nullopt;
}

}  // namespace nf::dsp::protocol
