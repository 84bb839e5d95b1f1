#include "refmodel/top/frame_fifo.hpp"

namespace nf::ref::top {

FrameFifo::FrameFifo(unsigned depth_log2, unsigned time_depth_log2)
    : depth_log2_(depth_log2), time_depth_log2_(time_depth_log2), data_(depth_log2, 10), time_(time_depth_log2, 32) {
  reset();
}

void FrameFifo::reset() {
  data_.reset();
  time_.reset();
  keep_ = overflow_ = done_ = word_lost_ = false;
  drops_ = 0;
  ftime_ = 0;
  update_outputs();
}

const FrameFifoOutput& FrameFifo::tick(const FrameFifoInput& in) {
  const serial::FifoOutput d = data_.output();
  const serial::FifoOutput t = time_.output();
  const std::uint32_t free = (1u << depth_log2_) - d.count;
  const bool fits = free >= (in.cfg_frame_len & 0x7Fu) && free != 0 && t.count != (1u << time_depth_log2_);
  const bool first = in.s_valid && in.s_first;
  const bool keep_word = in.s_valid && (in.s_first ? fits : keep_);
  const bool pop = in.rd && d.rd_valid;
  const bool pop_first = pop && ((d.rd_data >> 8) & 1u) != 0;
  const std::uint32_t word =
      (static_cast<std::uint32_t>(in.s_last) << 9) | (static_cast<std::uint32_t>(in.s_first) << 8) | in.s_data;

  word_lost_ = keep_word && d.full && !pop;
  data_.tick(serial::FifoInput{keep_word, word, pop, in.clear_overflow});
  time_.tick(serial::FifoInput{first && fits, in.s_time, pop_first, false});

  if (pop_first) ftime_ = static_cast<std::uint32_t>(t.rd_data);
  overflow_ = (overflow_ && !in.clear_overflow) || word_lost_;
  if (first) {
    keep_ = fits;
    if (!fits) {
      drops_ = static_cast<std::uint16_t>(drops_ + 1);
      overflow_ = true;
    }
  }
  done_ = keep_word && in.s_last;
  update_outputs();
  return out_;
}

void FrameFifo::update_outputs() {
  const serial::FifoOutput& d = data_.output();
  out_.rd_word = d.rd_valid ? static_cast<std::uint16_t>(0x8000u | (d.rd_data & 0x3FFu)) : 0;
  out_.frame_time = ftime_;
  out_.count = d.count;
  out_.overflow = overflow_;
  out_.drop_count = drops_;
  out_.frame_done = done_;
}

}  // namespace nf::ref::top
