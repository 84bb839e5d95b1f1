#pragma once
// Generated from ${source} by ${script}: do not edit (change the json and rebuild).
// Word addresses of the FPGA registers on the DSP's external memory interface, their reset
// values and field shifts/masks (masks already shifted into place). docs/registers.md
// describes each register; a 32-bit register is two words, kXLo (bits 15:0) and kXHi
// (bits 31:16): read Lo first, it captures Hi.

#include <cstdint>

namespace nf::dsp::hal::reg {
${blocks}

}  // namespace nf::dsp::hal::reg
