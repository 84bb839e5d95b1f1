#pragma once
// HLS kernel of the frame engine: the same block as rtl/serial/nf_frame_engine.sv and the refmodel
// nf::ref::serial::FrameEngine (refmodel/serial/frame_engine.hpp, the specification), for Vitis HLS
// (xc7a35t, 10 ns): free-running (ap_ctrl_none, PIPELINE II=1), one call per clock. Each call is
// one clock of one port, in turn (slot 0 .. kFrameEnginePorts - 1): the frame_asm kernel's step
// (hls/frame_asm/frame_asm_step.hpp) on that port's registers, every port's ring in one memory.
// C simulation: frame_engine_test.cpp, against the refmodel.

#include "frame_asm.hpp"

namespace nf::hls::serial {

inline constexpr unsigned kFrameEnginePorts = 6;  // nf_frame_engine's NPorts in the top

struct FrameEngineIn {
  FrameAsmIn port[kFrameEnginePorts];
};

struct FrameEngineProfiles {
  FrameProfileRegs port[kFrameEnginePorts];
};

struct FrameEngineCounters {
  uint_t<32> good, checksum_errors, skipped, overruns, line_errors;
};

struct FrameEngineOut {
  bool ready[kFrameEnginePorts];
  bool valid;
  uint_t<3> port;
  uint_t<8> data;
  bool first;
  bool last;
  uint_t<32> time;
  FrameEngineCounters counters[kFrameEnginePorts];
};

}  // namespace nf::hls::serial

void frame_engine(const nf::hls::serial::FrameEngineIn& s, const nf::hls::serial::FrameEngineProfiles& cfg,
                  nf::hls::serial::FrameEngineOut& m);
