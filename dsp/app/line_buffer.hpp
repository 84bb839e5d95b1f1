#pragma once
// Bytes of an ASCII port (compass, GPS, host) into lines: a line ends at LF (a CR before it is
// dropped). A line longer than the capacity is discarded whole, up to its LF, and counted. The
// capacity counts what a line holds before its LF (the CR included): line_capacity_for() gives the
// one for sentences of a length counted from the first character to the LF, as NMEA counts.

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

namespace nf::dsp::app {

constexpr std::size_t line_capacity_for(std::size_t length_with_crlf) { return length_with_crlf - 1; }

class LineBuffer {
 public:
  explicit LineBuffer(std::size_t capacity = 96) : capacity_(capacity) { line_.reserve(capacity); }

  // The completed line (valid until the next push), or nothing.
  std::optional<std::string_view> push(char c) {
    if (c == '\n') {
      const bool was_overlong = overlong_;
      overlong_ = false;
      if (was_overlong) {
        line_.clear();
        return std::nullopt;
      }
      if (!line_.empty() && line_.back() == '\r') line_.pop_back();
      done_.swap(line_);
      line_.clear();
      return std::string_view(done_);
    }
    if (overlong_) return std::nullopt;
    if (line_.size() >= capacity_) {
      overlong_ = true;
      ++overlong_lines_;
      line_.clear();
      return std::nullopt;
    }
    line_.push_back(c);
    return std::nullopt;
  }
  unsigned long overlong_lines() const { return overlong_lines_; }

 private:
  std::size_t capacity_;
  std::string line_, done_;
  bool overlong_ = false;
  unsigned long overlong_lines_ = 0;
};

}  // namespace nf::dsp::app
