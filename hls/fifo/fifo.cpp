#include "fifo.hpp"

void fifo(bool wr_valid, nf::hls::uint_t<nf::hls::serial::kFifoWidth> wr_data, bool rd_ready, bool clear_overrun,
          nf::hls::serial::FifoOut& m) {
// The vendor tool's pragma syntax (no spaces around =): not clang-format's.
// clang-format off
#pragma HLS INTERFACE mode=ap_ctrl_none port=return
#pragma HLS INTERFACE mode=ap_none port=wr_valid
#pragma HLS INTERFACE mode=ap_none port=wr_data
#pragma HLS INTERFACE mode=ap_none port=rd_ready
#pragma HLS INTERFACE mode=ap_none port=clear_overrun
#pragma HLS INTERFACE mode=ap_none port=m
#pragma HLS DISAGGREGATE variable=m
#pragma HLS PIPELINE II=1
  // clang-format on
  using nf::hls::uint_t;
  constexpr int W = nf::hls::serial::kFifoWidth, A = nf::hls::serial::kFifoDepthLog2;

  // Registers and the memory (no reset: contents shown only where written).
  static uint_t<W> mem_data[1 << A];
  static bool mem_gap[1 << A];
  static uint_t<A + 1> wr = 0, rd = 0;
  static bool gap_pending = false, overrun = false;
  static bool pushed = false;  // a word was written at the last call (not readable yet if alone)
  static uint_t<16> overrun_count = 0;

  const uint_t<A + 1> count = wr - rd;
  const bool full = count == (1 << A);
  const bool readable = count != 0 && !(pushed && count == 1);
  const bool pop = rd_ready && readable;
  const bool push = wr_valid && (!full || pop);
  const bool drop = wr_valid && !push;

  if (push) {
    mem_data[wr.range(A - 1, 0)] = wr_data;
    mem_gap[wr.range(A - 1, 0)] = gap_pending;
    wr = wr + 1;
  }
  if (pop) rd = rd + 1;
  gap_pending = drop || (gap_pending && !push);
  overrun = drop || (overrun && !clear_overrun);
  if (drop) overrun_count = overrun_count + 1;
  pushed = push;

  const uint_t<A + 1> count_n = wr - rd;
  m.rd_valid = count_n != 0 && !(pushed && count_n == 1);
  m.rd_data = mem_data[rd.range(A - 1, 0)];
  m.rd_gap = mem_gap[rd.range(A - 1, 0)];
  m.full = count_n == (1 << A);
  m.count = count_n;
  m.overrun = overrun;
  m.overrun_count = overrun_count;
}
