#pragma once
// One clock of the frame assembler as an HLS function on its state: the body of the frame_asm
// kernel (one port, its own ring) and of the frame_engine kernel (one port per clock, every port's
// ring in one memory at ring_base = port * 64). The specification is the refmodel
// nf::ref::serial::FrameAsm (refmodel/serial/frame_asm.hpp); the checksums are the refmodel's
// (refmodel/serial/checksum.hpp), not a copy.

#include "frame_asm.hpp"
#include "refmodel/serial/checksum.hpp"
#include "refmodel/serial/generated/serial_consts.hpp"

namespace nf::hls::serial {

inline constexpr unsigned kRing = nf::ref::serial::Consts::kRingSize;  // refmodel/serial/serial_consts.json

// The ring's entries, as four memories of one word per entry.
struct FrameRing {
  uint_t<8>* data;
  uint_t<32>* time;
  bool* err;
  bool* gap;
};

// The registers of one port (no ring).
struct FrameAsmState {
  bool emit = false;
  bool took = false;         // a byte was taken at the last step: not readable by the scanner yet
  uint_t<7> wr = 0, st = 0;  // write pointer, candidate start
  uint_t<6> k = 0;
  uint_t<32> cs = 0;
  bool cs_ok = false;
  uint_t<32> frame_time = 0;
  FrameAsmOut out = {true, false, 0, false, false, 0, 0, 0, 0, 0, 0};
};

inline void frame_asm_step(FrameAsmState& r, const FrameRing& ring, unsigned ring_base, const FrameAsmIn& s,
                           const FrameProfileRegs& cfg) {
#pragma HLS INLINE
  using nf::ref::ChecksumKind;
  const auto kind = static_cast<ChecksumKind>(cfg.checksum.to_uint());
  const uint_t<7> cs_size = uint_t<7>(nf::ref::checksum_size(kind));
  const uint_t<7> last_k = cfg.frame_len - 1;
  const uint_t<7> cs_start = cfg.frame_len - cs_size;
  const uint_t<7> p = r.st + r.k;
  const unsigned a = ring_base + p.range(5, 0);
  const uint_t<8> b = ring.data[a];
  const uint_t<32> b_time = ring.time[a];
  const bool b_err = ring.err[a], b_gap = ring.gap[a];

  bool emit_n = r.emit, cs_ok_n = r.cs_ok;
  uint_t<7> st_n = r.st;
  uint_t<6> k_n = r.k;
  uint_t<32> cs_n = r.cs, frame_time_n = r.frame_time;
  FrameAsmOut out_n = r.out;
  out_n.valid = false;

  if (r.emit) {
    out_n.valid = true;
    out_n.data = b;
    out_n.first = r.k == 0;
    out_n.last = uint_t<7>(r.k) == last_k;
    out_n.time = r.frame_time;
    if (uint_t<7>(r.k) == last_k) {
      emit_n = false;
      st_n = r.st + cfg.frame_len;
      k_n = 0;
      out_n.good = r.out.good + 1;
    } else {
      k_n = r.k + 1;
    }
  } else if (p != r.wr && !(r.took && p == uint_t<7>(r.wr - 1))) {
    const uint_t<8> sync_byte =
        r.k < 4 ? uint_t<8>(cfg.sync.range(8 * r.k.to_uint() + 7, 8 * r.k.to_uint())) : uint_t<8>(0);
    if (b_gap && r.k != 0) {  // bytes dropped before this one: restart here
      out_n.skipped = r.out.skipped + r.k;
      st_n = p;
      k_n = 0;
    } else if (b_err) {  // no frame can hold this byte
      out_n.skipped = r.out.skipped + r.k + 1;
      st_n = p + 1;
      k_n = 0;
    } else if (r.k < cfg.sync_len && b != sync_byte) {  // not a header here
      out_n.skipped = r.out.skipped + 1;
      st_n = r.st + 1;
      k_n = 0;
    } else {
      const uint_t<32> cs_in = r.k == 0 ? uint_t<32>(nf::ref::checksum_initial(kind)) : r.cs;
      if (r.k == 0) frame_time_n = b_time;
      if (uint_t<7>(r.k) >= cs_start) {
        const uint_t<8> top = uint_t<8>(cs_in >> (8 * (cs_size.to_uint() - 1)));
        cs_ok_n = (uint_t<7>(r.k) == cs_start || r.cs_ok) && b == top;
        cs_n = cs_in << 8;
      } else if (r.k >= cfg.checksum_from) {
        cs_n = nf::ref::checksum_update(kind, cs_in.to_uint(), static_cast<std::uint8_t>(b.to_uint()));
      } else {
        cs_n = cs_in;
      }
      if (uint_t<7>(r.k) == last_k) {
        if (cs_ok_n) {
          emit_n = true;
          k_n = 0;
        } else {
          out_n.checksum_errors = r.out.checksum_errors + 1;
          out_n.skipped = r.out.skipped + 1;
          st_n = r.st + 1;
          k_n = 0;
        }
      } else {
        k_n = r.k + 1;
      }
    }
  }

  // The input side: a byte is taken unless the ring is full.
  r.took = s.valid && r.out.ready;
  if (r.took) {
    const unsigned w = ring_base + r.wr.range(5, 0);
    ring.data[w] = s.data;
    ring.time[w] = s.time;
    ring.err[w] = s.err;
    ring.gap[w] = s.gap;
    r.wr = r.wr + 1;
    if (s.gap) out_n.overruns = r.out.overruns + 1;
    if (s.err) out_n.line_errors = r.out.line_errors + 1;
  }

  r.emit = emit_n;
  r.st = st_n;
  r.k = k_n;
  r.cs = cs_n;
  r.cs_ok = cs_ok_n;
  r.frame_time = frame_time_n;
  out_n.ready = uint_t<7>(r.wr - r.st) != kRing;
  r.out = out_n;
}

}  // namespace nf::hls::serial
