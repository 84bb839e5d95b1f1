#pragma once
// The checks every binary sensor frame gets before its fields are read: length, header and
// checksum against the port's profile (refmodel/serial/frame_profile.hpp, the one definition).

#include <cstddef>
#include <cstdint>
#include <optional>

#include "dsp/common/expected.hpp"
#include "refmodel/serial/frame_profile.hpp"

namespace nf::dsp::protocol {

// The reason `frame` (n bytes) is not a whole, intact frame of `profile`, or nothing when it is.
std::optional<Error> check_binary_frame(const ref::FrameProfile& profile, const std::uint8_t* frame, std::size_t n);

}  // namespace nf::dsp::protocol
