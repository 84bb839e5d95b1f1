#include "frame_engine.hpp"

#include "frame_asm_step.hpp"

void frame_engine(const nf::hls::serial::FrameEngineIn& s, const nf::hls::serial::FrameEngineProfiles& cfg,
                  nf::hls::serial::FrameEngineOut& m) {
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
  constexpr unsigned kPorts = kFrameEnginePorts;
  // Every port's ring in one memory (port j's at j * 64), every port's registers; no reset of the
  // rings: only entries written since reset are read.
  static uint_t<8> ring_data[kPorts * kRing];
  static uint_t<32> ring_time[kPorts * kRing];
  static bool ring_err[kPorts * kRing], ring_gap[kPorts * kRing];
  static FrameAsmState r[kPorts];
  static unsigned slot = 0;
  static bool ticked = false;
  static unsigned last = 0;
  static FrameEngineOut out = {};

  // The counters of the port stepped at the last call show from this one.
  if (ticked) {
    const FrameAsmOut& o = r[last].out;
    out.counters[last] = FrameEngineCounters{o.good, o.checksum_errors, o.skipped, o.overruns, o.line_errors};
  }
  const unsigned j = slot;
  frame_asm_step(r[j], FrameRing{ring_data, ring_time, ring_err, ring_gap}, j * kRing, s.port[j], cfg.port[j]);
  const FrameAsmOut& o = r[j].out;
  out.valid = o.valid;
  out.port = j;
  if (o.valid) {
    out.data = o.data;
    out.first = o.first;
    out.last = o.last;
    out.time = o.time;
  }
  ticked = true;
  last = j;
  slot = j + 1 == kPorts ? 0 : j + 1;
  for (unsigned i = 0; i < kPorts; ++i) out.ready[i] = i == slot && r[i].out.ready;
  m = out;
}
