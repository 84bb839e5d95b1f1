#pragma once
// Cycle-accurate model of the frame FIFO nf_frame_fifo (rtl/top/nf_frame_fifo.sv), the RTL's ports
// as its inputs and outputs. Good frames come in one word per clock ({last, first, data} and the
// frame's start-bit time), the DSP pops one word per read. The contract:
//   - at a frame's first word the FIFO decides for the whole frame: it is kept when
//     cfg_frame_len words fit in the data FIFO (Depth words, counted before this clock's pop; at
//     least one word free, also with cfg_frame_len = 0) and the time FIFO (TimeDepth frames) has a
//     free entry; otherwise every word of it is dropped,
//     drop_count counts the frame (16 bits, wrapping) and overflow is set;
//   - a word of a kept frame that finds the data FIFO full anyway (a frame longer than
//     cfg_frame_len: the profile changed while it came in) is lost in nf_fifo and sets overflow too;
//   - overflow is sticky until clear_overflow (one clock); a loss in the clearing clock sets it again;
//   - the frame's time enters the time FIFO with its first word; the read that pops a first word
//     moves that time to frame_time (from the next clock on);
//   - rd_word = {valid, 5'b0, last, first, data} of the oldest word (0 when empty: rd pops nothing);
//   - frame_done is high for the one clock after a kept frame's last word (the interrupt event);
//   - both FIFOs are nf_fifo (refmodel/serial/fifo.hpp): a word is readable from the second clock
//     after it was written, count counts it at once.
// Every output is a register or decoded from registers.

#include <cstdint>

#include "refmodel/serial/fifo.hpp"
#include "refmodel/top/generated/top_consts.hpp"

namespace nf::ref::top {

struct FrameFifoInput {
  bool s_valid = false;            // s_valid_i
  std::uint8_t s_data = 0;         // s_data_i
  bool s_first = false;            // s_first_i
  bool s_last = false;             // s_last_i
  std::uint32_t s_time = 0;        // s_time_i
  std::uint8_t cfg_frame_len = 0;  // cfg_frame_len_i[6:0]
  bool rd = false;                 // rd_i
  bool clear_overflow = false;     // clear_overflow_i
};

struct FrameFifoOutput {
  std::uint16_t rd_word = 0;     // rd_word_o
  std::uint32_t frame_time = 0;  // frame_time_o
  std::uint32_t count = 0;       // count_o
  bool overflow = false;         // overflow_o
  std::uint16_t drop_count = 0;  // drop_count_o
  bool frame_done = false;       // frame_done_o
};

class FrameFifo {
 public:
  // depth_log2 / time_depth_log2: the RTL's Depth and TimeDepth (refmodel/top/top_consts.json).
  explicit FrameFifo(unsigned depth_log2 = Consts::kFrameFifoWordsLog2,
                     unsigned time_depth_log2 = Consts::kFrameFifoFramesLog2);
  void reset();
  const FrameFifoOutput& tick(const FrameFifoInput& in);
  const FrameFifoOutput& output() const { return out_; }
  std::uint32_t depth() const { return 1u << depth_log2_; }
  std::uint32_t time_count() const { return time_.output().count; }
  // A word of a kept frame was lost in the data FIFO at the last edge.
  bool word_lost() const { return word_lost_; }

 private:
  void update_outputs();

  unsigned depth_log2_, time_depth_log2_;
  serial::Fifo data_, time_;
  bool keep_ = false, overflow_ = false, done_ = false, word_lost_ = false;
  std::uint16_t drops_ = 0;
  std::uint32_t ftime_ = 0;
  FrameFifoOutput out_;
};

}  // namespace nf::ref::top
