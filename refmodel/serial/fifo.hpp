#pragma once
// Cycle-accurate model of the receive FIFO nf_fifo (rtl/serial/nf_fifo.sv): Depth words (a power
// of two) of Width bits (at most 63 here), one write port with no back-pressure (a receiver's
// strobe) and a valid/ready read port. Nothing is dropped silently:
//   - a word written while the FIFO is full and not read in the same clock is an overrun: it is
//     dropped, the sticky overrun flag is set (until clear_overrun_i; an overrun in the clearing
//     clock sets it again) and the overrun counter (CountWidth bits, wrapping) counts it;
//   - the next word that is stored carries the gap bit (rd_gap_o): words are missing before it;
//   - a word written while full in a clock where the oldest word is read is stored, no overrun.
// The FIFO does not look inside a word: a receiver's error flags travel as data bits and cannot
// cause an overrun (the field failure mode "overrun raised by a parity or framing error while the
// FIFO is full" cannot happen by construction; the testbenches check it anyway).
// The memory is read one clock ahead (block RAM friendly): a word written into an empty FIFO is
// readable (rd_valid_o) from the second clock after it was written; count_o and full_o count it at
// once. rd_data_o and rd_gap_o are meaningful while rd_valid_o.
// Every output is a register or decoded from registers: outputs after an edge depend only on the
// state, not on the inputs of the next clock.

#include <cstddef>
#include <cstdint>
#include <vector>

namespace nf::ref::serial {

struct FifoInput {
  bool wr_valid = false;       // wr_valid_i
  std::uint64_t wr_data = 0;   // wr_data_i[Width-1:0]
  bool rd_ready = false;       // rd_ready_i
  bool clear_overrun = false;  // clear_overrun_i
};

struct FifoOutput {
  bool rd_valid = false;            // rd_valid_o: a word is readable
  std::uint64_t rd_data = 0;        // rd_data_o: the oldest word (meaningful when rd_valid)
  bool rd_gap = false;              // rd_gap_o: words were dropped just before this one
  bool full = false;                // full_o
  std::uint32_t count = 0;          // count_o: words stored, 0..Depth
  bool overrun = false;             // overrun_o (sticky)
  std::uint32_t overrun_count = 0;  // overrun_count_o[CountWidth-1:0]
};

class Fifo {
 public:
  Fifo(unsigned depth_log2, unsigned width, unsigned count_width = 16);
  void reset();
  const FifoOutput& tick(const FifoInput& in);
  const FifoOutput& output() const { return out_; }
  std::size_t depth() const { return mem_.size(); }
  // Words were dropped since the last word stored: the next word stored carries the gap bit.
  bool gap_pending() const { return gap_pending_; }

 private:
  void update_outputs();

  unsigned depth_log2_;
  std::uint64_t width_mask_;
  std::uint32_t count_mask_;
  std::vector<std::uint64_t> mem_;  // word | gap << width
  unsigned width_;
  std::uint32_t wr_ = 0, rd_ = 0;  // pointers with one extra bit (full vs empty)
  bool gap_pending_ = false;
  bool pushed_ = false;  // a word was written at the last edge
  bool overrun_ = false;
  std::uint32_t overrun_count_ = 0;
  FifoOutput out_;
};

}  // namespace nf::ref::serial
