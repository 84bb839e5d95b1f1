#include "frame_asm.hpp"

#include "refmodel/serial/checksum.hpp"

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
  using nf::hls::uint_t;
  using nf::ref::ChecksumKind;
  constexpr unsigned kRing = nf::ref::serial::Consts::kRingSize;  // refmodel/serial/serial_consts.json

  // Registers and the ring memory (no reset: only entries written since reset are read).
  static uint_t<8> ring_data[kRing];
  static uint_t<32> ring_time[kRing];
  static bool ring_err[kRing], ring_gap[kRing];
  static bool emit = false;
  static bool took = false;         // a byte was taken at the last call: not readable by the scanner yet
  static uint_t<7> wr = 0, st = 0;  // write pointer, candidate start
  static uint_t<6> k = 0;
  static uint_t<32> cs = 0;
  static bool cs_ok = false;
  static uint_t<32> frame_time = 0;
  static nf::hls::serial::FrameAsmOut out = {true, false, 0, false, false, 0, 0, 0, 0, 0, 0};

  const auto kind = static_cast<ChecksumKind>(cfg.checksum.to_uint());
  const uint_t<7> cs_size = uint_t<7>(nf::ref::checksum_size(kind));
  const uint_t<7> last_k = cfg.frame_len - 1;
  const uint_t<7> cs_start = cfg.frame_len - cs_size;
  const uint_t<7> p = st + k;
  const unsigned a = p.range(5, 0);
  const uint_t<8> b = ring_data[a];
  const uint_t<32> b_time = ring_time[a];
  const bool b_err = ring_err[a], b_gap = ring_gap[a];

  bool emit_n = emit, cs_ok_n = cs_ok;
  uint_t<7> st_n = st;
  uint_t<6> k_n = k;
  uint_t<32> cs_n = cs, frame_time_n = frame_time;
  nf::hls::serial::FrameAsmOut out_n = out;
  out_n.valid = false;

  if (emit) {
    out_n.valid = true;
    out_n.data = b;
    out_n.first = k == 0;
    out_n.last = uint_t<7>(k) == last_k;
    out_n.time = frame_time;
    if (uint_t<7>(k) == last_k) {
      emit_n = false;
      st_n = st + cfg.frame_len;
      k_n = 0;
      out_n.good = out.good + 1;
    } else {
      k_n = k + 1;
    }
  } else if (p != wr && !(took && p == uint_t<7>(wr - 1))) {
    const uint_t<8> sync_byte = k < 4 ? uint_t<8>(cfg.sync.range(8 * k.to_uint() + 7, 8 * k.to_uint())) : uint_t<8>(0);
    if (b_gap && k != 0) {  // bytes dropped before this one: restart here
      out_n.skipped = out.skipped + k;
      st_n = p;
      k_n = 0;
    } else if (b_err) {  // no frame can hold this byte
      out_n.skipped = out.skipped + k + 1;
      st_n = p + 1;
      k_n = 0;
    } else if (k < cfg.sync_len && b != sync_byte) {  // not a header here
      out_n.skipped = out.skipped + 1;
      st_n = st + 1;
      k_n = 0;
    } else {
      const uint_t<32> cs_in = k == 0 ? uint_t<32>(nf::ref::checksum_initial(kind)) : cs;
      if (k == 0) frame_time_n = b_time;
      if (uint_t<7>(k) >= cs_start) {
        const uint_t<8> top = uint_t<8>(cs_in >> (8 * (cs_size.to_uint() - 1)));
        cs_ok_n = (uint_t<7>(k) == cs_start || cs_ok) && b == top;
        cs_n = cs_in << 8;
      } else if (k >= cfg.checksum_from) {
        cs_n = nf::ref::checksum_update(kind, cs_in.to_uint(), static_cast<std::uint8_t>(b.to_uint()));
      } else {
        cs_n = cs_in;
      }
      if (uint_t<7>(k) == last_k) {
        if (cs_ok_n) {
          emit_n = true;
          k_n = 0;
        } else {
          out_n.checksum_errors = out.checksum_errors + 1;
          out_n.skipped = out.skipped + 1;
          st_n = st + 1;
          k_n = 0;
        }
      } else {
        k_n = k + 1;
      }
    }
  }

  // The input side: a byte is taken unless the ring is full.
  took = s.valid && out.ready;
  if (took) {
    const unsigned w = wr.range(5, 0);
    ring_data[w] = s.data;
    ring_time[w] = s.time;
    ring_err[w] = s.err;
    ring_gap[w] = s.gap;
    wr = wr + 1;
    if (s.gap) out_n.overruns = out.overruns + 1;
    if (s.err) out_n.line_errors = out.line_errors + 1;
  }

  emit = emit_n;
  st = st_n;
  k = k_n;
  cs = cs_n;
  cs_ok = cs_ok_n;
  frame_time = frame_time_n;
  out_n.ready = uint_t<7>(wr - st) != kRing;
  out = out_n;
  m = out;
}
