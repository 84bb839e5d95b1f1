#pragma once
// A fixed delay of N clock cycles: what a chain of N registers does to a value. push() is one
// clock edge: it stores the new input and returns what leaves the chain (the input of N cycles ago,
// or the reset value during the first N cycles). Models nf_sync2 (N = 2) and pipeline latencies.

#include <array>
#include <cstddef>

namespace nf::ref {

template <class T, std::size_t N>
class DelayLine {
  static_assert(N >= 1, "a delay line has at least one register");

 public:
  explicit DelayLine(const T& reset_value = T{}) : reset_value_(reset_value) { reset(); }

  void reset() {
    stages_.fill(reset_value_);
    head_ = 0;
  }

  // The register outputs as they are now (before the edge): the value pushed N edges ago.
  const T& out() const { return stages_[head_]; }

  // One clock edge with `in` at the input; returns the new output.
  const T& push(const T& in) {
    stages_[head_] = in;  // the oldest entry leaves, the new one takes its slot
    head_ = (head_ + 1) % N;
    return stages_[head_];
  }

 private:
  T reset_value_;
  std::array<T, N> stages_{};
  std::size_t head_ = 0;  // the oldest entry: the chain's output
};

}  // namespace nf::ref
