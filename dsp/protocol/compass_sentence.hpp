#pragma once
// The electronic compass's ASCII sentence `hhh.h,rrr.r,ppp.p\r\n` (heading, roll, pitch in degrees;
// DESIGN.md "Serial protocols"). Only the heading is used: the coarse step of the workflow.

#include <string_view>

#include "dsp/common/expected.hpp"

namespace nf::dsp::protocol {

struct CompassReading {
  double heading_rad = 0.0;  // magnetic, [0, 2 pi)
  double roll_rad = 0.0;
  double pitch_rad = 0.0;
};

// One line, with or without its CR LF. Refuses anything but three decimal fields ("fields"),
// a heading outside [0, 360) ("heading"), roll or pitch outside [-180, 180] ("roll", "pitch").
Expected<CompassReading> decode_compass_sentence(std::string_view line);

}  // namespace nf::dsp::protocol
