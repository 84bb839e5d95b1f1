#include "refmodel/serial/fifo.hpp"

namespace nf::ref::serial {

Fifo::Fifo(unsigned depth_log2, unsigned width, unsigned count_width)
    : depth_log2_(depth_log2),
      width_mask_(width >= 64 ? ~0ULL : (1ULL << width) - 1),
      count_mask_(count_width >= 32 ? ~0u : (1u << count_width) - 1),
      mem_(std::size_t{1} << depth_log2, 0),
      width_(width) {
  reset();
}

void Fifo::reset() {
  // The memory has no reset; rd_data_o shows whatever it holds while rd_valid_o is low (the
  // testbenches compare rd_data_o only while rd_valid_o).
  wr_ = rd_ = 0;
  gap_pending_ = false;
  pushed_ = false;
  overrun_ = false;
  overrun_count_ = 0;
  update_outputs();
}

const FifoOutput& Fifo::tick(const FifoInput& in) {
  const std::uint32_t ptr_mask = (2u << depth_log2_) - 1;
  const std::uint32_t addr_mask = (1u << depth_log2_) - 1;
  const bool full = ((wr_ - rd_) & ptr_mask) == (1u << depth_log2_);
  const bool pop = in.rd_ready && out_.rd_valid;
  const bool push = in.wr_valid && (!full || pop);
  const bool drop = in.wr_valid && !push;

  if (push) {
    mem_[wr_ & addr_mask] = (in.wr_data & width_mask_) | (static_cast<std::uint64_t>(gap_pending_) << width_);
    wr_ = (wr_ + 1) & ptr_mask;
  }
  if (pop) rd_ = (rd_ + 1) & ptr_mask;
  gap_pending_ = drop || (gap_pending_ && !push);
  overrun_ = drop || (overrun_ && !in.clear_overrun);
  if (drop) overrun_count_ = (overrun_count_ + 1) & count_mask_;
  pushed_ = push;
  update_outputs();
  return out_;
}

void Fifo::update_outputs() {
  const std::uint32_t ptr_mask = (2u << depth_log2_) - 1;
  const std::uint32_t addr_mask = (1u << depth_log2_) - 1;
  const std::uint32_t count = (wr_ - rd_) & ptr_mask;
  const std::uint64_t word = mem_[rd_ & addr_mask];
  // The word written at the last edge into an otherwise empty FIFO is not readable yet.
  out_.rd_valid = count != 0 && !(pushed_ && count == 1);
  out_.rd_data = word & width_mask_;
  out_.rd_gap = ((word >> width_) & 1u) != 0;
  out_.full = count == (1u << depth_log2_);
  out_.count = count;
  out_.overrun = overrun_;
  out_.overrun_count = overrun_count_;
}

}  // namespace nf::ref::serial
