#pragma once
// HLS kernel of the frame assembler: one port's step, the refmodel nf::ref::serial::FrameAsm
// (refmodel/serial/frame_asm.hpp, the specification), for Vitis HLS (xc7a35t, 10 ns): free-running
// (ap_ctrl_none, PIPELINE II=1), one call per step (the RTL's nf_frame_asm is nf_frame_engine on one
// port, a step at one edge in four; the frame_engine kernel calls this step for each port); the ring
// buffer is a 64-entry memory with one write (the input byte) and one read (the scanner) a clock.
// The checksums are the refmodel's (refmodel/serial/checksum.hpp: checksum_initial,
// checksum_update), not a copy. C simulation: frame_asm_test.cpp, against the refmodel.

#include "nf_hls/int.hpp"

namespace nf::hls::serial {

struct FrameProfileRegs {
  uint_t<32> sync;
  uint_t<3> sync_len;
  uint_t<7> frame_len;
  uint_t<3> checksum;
  uint_t<6> checksum_from;
};

struct FrameAsmIn {
  bool valid;
  uint_t<8> data;
  uint_t<32> time;
  bool err;
  bool gap;
};

struct FrameAsmOut {
  bool ready;
  bool valid;
  uint_t<8> data;
  bool first;
  bool last;
  uint_t<32> time;
  uint_t<32> good, checksum_errors, skipped, overruns, line_errors;
};

}  // namespace nf::hls::serial

void frame_asm(const nf::hls::serial::FrameAsmIn& s, const nf::hls::serial::FrameProfileRegs& cfg,
               nf::hls::serial::FrameAsmOut& m);
