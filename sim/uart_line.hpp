#pragma once
// The waveform on a UART line, clock by clock: what a sensor's transmitter puts on the wire, as
// the FPGA's receiver samples it. For the RTL testbenches and the virtual platform.
//
// A sender with its own bit rate (nominal baud times 1 + rate_error) sends characters (start bit,
// 8 data bits LSB first, parity, stop bits), idle time and breaks; optional impairments: bit
// errors (each bit of a character inverted with a probability: a bit error rate) and glitches
// (the line inverted for 1..max clocks, at random clocks). Bit edges fall at real-valued times;
// next() gives the line level of one clock of the receiver (the level at the clock's start).
// Characters are queued ahead of the clock; a testbench tops the queue up as the simulation runs
// (queued_until()), so a long stream never sits in memory.

#include <cstdint>
#include <deque>

#include <boost/random/mersenne_twister.hpp>

namespace nf::sim {

struct UartLineConfig {
  double clock_hz = 100e6;   // the receiver's clock
  double baud = 115200;      // nominal rate
  double rate_error = 0.0;   // the sender's rate is baud * (1 + rate_error): > 0 is a fast sender
  std::uint8_t parity = 0;   // 0 none, 1 even, 2 odd (as cfg_parity_i)
  int stop_bits = 1;         // 1 or 2
  double start_clock = 0.0;  // the time the line becomes available (a fraction sets the phase)
};

// One character and what to do to it.
struct UartChar {
  std::uint8_t data = 0;
  double idle_bits_before = 0.0;  // idle (high) time before its start bit, in the sender's bits
  bool bad_parity = false;        // send the wrong parity bit
  bool bad_stop = false;          // send the (first) stop bit low: a framing error
  int stop_bits = 0;              // 0: the line's; 1 or 2: this character's (a sender with 1 stop bit)
  double glitch_at = -1.0;        // >= 0: invert the line from this many bits after the start edge
  unsigned glitch_clocks = 0;     // for this many receiver clocks
};

// What was sent, for the testbench's expectations.
struct SentChar {
  double start_clock = 0.0;  // the start bit's falling edge, in receiver clocks
  std::uint8_t data = 0;     // the byte as intended
  bool bad_parity = false, bad_stop = false;
  int bit_errors = 0;     // bits the bit error rate inverted (start, data, parity, stop)
  bool is_break = false;  // a break (line low), not a character
};

class UartLine {
 public:
  explicit UartLine(const UartLineConfig& cfg, std::uint64_t seed = 1);

  void send(const UartChar& c);
  void send(std::uint8_t data) { send(UartChar{data}); }
  void idle(double bits);        // the line high for this many sender bits
  void line_break(double bits);  // the line low for this many sender bits (then high again)

  // Each bit of every character queued from now on is inverted with probability p.
  void set_bit_error_rate(double p) { ber_ = p; }
  // From the current clock on: at each clock a glitch starts with probability p (the gaps between
  // glitches are geometric), inverting the line for a number of clocks uniform in 1..max_len.
  void set_glitches(double p_per_clock, unsigned max_len);

  // The line during the next receiver clock.
  bool next();

  std::uint64_t clock() const { return clock_; }     // clocks produced so far
  double queued_until() const { return end_; }       // the end of what is queued, in clocks
  double bit_clocks() const { return bit_clocks_; }  // receiver clocks per sender bit
  std::uint64_t glitches() const { return glitches_; }

  // Characters and breaks sent, oldest first; the testbench pops what it has checked.
  std::deque<SentChar>& sent() { return sent_; }

 private:
  struct Segment {
    double end;  // the level holds until this time (receiver clocks)
    bool level;
  };
  void push_level(bool level, double bits);
  void add_glitch(double at_clock, unsigned clocks);
  double uniform();
  void schedule_glitch();

  UartLineConfig cfg_;
  double bit_clocks_;
  boost::random::mt19937_64 rng_;
  std::deque<Segment> segments_;
  double end_;
  std::uint64_t clock_ = 0;
  double ber_ = 0.0;
  double glitch_p_ = 0.0;
  unsigned glitch_max_ = 1;
  struct Glitch {
    std::uint64_t start;
    unsigned clocks;
  };
  std::deque<Glitch> placed_;          // glitches placed by characters, in time order
  std::uint64_t next_glitch_ = ~0ULL;  // clock at which the next random glitch starts
  unsigned glitch_left_ = 0;
  std::uint64_t glitches_ = 0;
  std::deque<SentChar> sent_;
};

}  // namespace nf::sim
