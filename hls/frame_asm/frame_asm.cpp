#include "frame_asm.hpp"

#include "frame_asm_step.hpp"

void frame_asm(const nf::hls::serial::FrameAsmIn& s, const nf::hls::serial::FrameProfileRegs& cfg,
               nf::hls::serial::FrameAsmOut& m) {
// The vendor tool's pragma syntax (no spaces around =): not clang-format's.
// clang-format off
#pragma HLS INTERFACE mode=ap_ctrl_none port=return
#pragma HLS INTERFACE mode=ap_none port=s
#pragma HLS INTERFACE mode=ap_stable port=cfg
#pragma HLS INTERFACE mode=ap_none port=m
#pragma HLS DISAGGREGATE variable=s
#pragma HLS DISAGGREGATE variable=cfg
#pragma HLS DISAGGREGATE variable=m
#pragma HLS PIPELINE II=1
  // clang-format on
  using namespace nf::hls::serial;
  using nf::hls::uint_t;
  // Registers and the ring memory (no reset: only entries written since reset are read).
  static uint_t<8> ring_data[kRing];
  static uint_t<32> ring_time[kRing];
  static bool ring_err[kRing], ring_gap[kRing];
  static FrameAsmState r;
  frame_asm_step(r, FrameRing{ring_data, ring_time, ring_err, ring_gap}, 0, s, cfg);
  m = r.out;
}
