#include "sim/uart_line.hpp"

#include <algorithm>
#include <cmath>

namespace nf::sim {

UartLine::UartLine(const UartLineConfig& cfg, std::uint64_t seed)
    : cfg_(cfg), bit_clocks_(cfg.clock_hz / (cfg.baud * (1.0 + cfg.rate_error))), rng_(seed), end_(cfg.start_clock) {
  if (end_ > 0) segments_.push_back(Segment{end_, true});  // idle until the start
}

double UartLine::uniform() { return static_cast<double>(rng_() >> 11) * 0x1.0p-53; }

void UartLine::push_level(bool level, double bits) {
  end_ += bits * bit_clocks_;
  if (!segments_.empty() && segments_.back().level == level) {
    segments_.back().end = end_;
  } else {
    segments_.push_back(Segment{end_, level});
  }
}

void UartLine::send(const UartChar& c) {
  if (c.idle_bits_before > 0) idle(c.idle_bits_before);
  // A character queued after the line went quiet starts now, not in the past.
  if (end_ < static_cast<double>(clock_)) end_ = static_cast<double>(clock_);
  SentChar s;
  s.start_clock = end_;
  s.data = c.data;
  s.bad_parity = c.bad_parity;
  s.bad_stop = c.bad_stop;
  auto bit = [&](bool level) {
    if (ber_ > 0 && uniform() < ber_) {
      level = !level;
      ++s.bit_errors;
    }
    push_level(level, 1.0);
  };
  bit(false);
  bool ones = false;
  for (int i = 0; i < 8; ++i) {
    const bool b = ((c.data >> i) & 1u) != 0;
    ones = ones != b;
    bit(b);
  }
  if (cfg_.parity == 1 || cfg_.parity == 2) {
    const bool p = (cfg_.parity == 2) != ones;  // even: the data's parity; odd: its complement
    bit(c.bad_parity ? !p : p);
  }
  const int stops = c.stop_bits > 0 ? c.stop_bits : cfg_.stop_bits;
  for (int i = 0; i < stops; ++i) bit(!(c.bad_stop && i == 0));
  if (c.glitch_at >= 0 && c.glitch_clocks > 0) add_glitch(s.start_clock + c.glitch_at * bit_clocks_, c.glitch_clocks);
  sent_.push_back(s);
}

void UartLine::idle(double bits) {
  if (end_ < static_cast<double>(clock_)) end_ = static_cast<double>(clock_);
  push_level(true, bits);
}

void UartLine::line_break(double bits) {
  if (end_ < static_cast<double>(clock_)) end_ = static_cast<double>(clock_);
  SentChar s;
  s.start_clock = end_;
  s.is_break = true;
  sent_.push_back(s);
  push_level(false, bits);
}

void UartLine::add_glitch(double at_clock, unsigned clocks) {
  // The first receiver clock at or after the time.
  const auto start = static_cast<std::uint64_t>(std::ceil(std::max(at_clock, static_cast<double>(clock_))));
  placed_.push_back(Glitch{start, clocks});
}

void UartLine::set_glitches(double p_per_clock, unsigned max_len) {
  glitch_p_ = p_per_clock;
  glitch_max_ = std::max(1u, max_len);
  next_glitch_ = ~0ULL;
  if (glitch_p_ > 0) {
    next_glitch_ = clock_;
    schedule_glitch();
  }
}

void UartLine::schedule_glitch() {
  // Geometric gap: clocks until the next glitch starts.
  const double u = std::max(uniform(), 1e-300);
  const double gap = glitch_p_ >= 1.0 ? 0.0 : std::floor(std::log(u) / std::log1p(-glitch_p_));
  next_glitch_ += 1 + static_cast<std::uint64_t>(std::min(gap, 1e15));
}

bool UartLine::next() {
  const double t = static_cast<double>(clock_);
  while (!segments_.empty() && segments_.front().end <= t) segments_.pop_front();
  bool level = segments_.empty() ? true : segments_.front().level;
  while (!placed_.empty() && placed_.front().start + placed_.front().clocks <= clock_) placed_.pop_front();
  if (!placed_.empty() && placed_.front().start <= clock_) level = !level;  // a placed glitch
  if (glitch_left_ == 0 && clock_ >= next_glitch_) {
    glitch_left_ = 1 + static_cast<unsigned>(uniform() * glitch_max_);
    if (glitch_left_ > glitch_max_) glitch_left_ = glitch_max_;
    ++glitches_;
    schedule_glitch();
  }
  if (glitch_left_ > 0) {
    level = !level;
    --glitch_left_;
  }
  ++clock_;
  return level;
}

}  // namespace nf::sim
