// The largest sender rate error the UART receiver tolerates (refmodel nf::ref::serial::UartRx, which
// the RTL matches bit for bit): for each rate and each sign, the error at which the first byte is
// lost, wrong or flagged. Worst-case traffic: random bytes back to back with one stop bit (the
// next start bit right after the stop bit), 8N1 and 8E2; also with random idle gaps; every byte
// from a random sub-clock phase. A coarse scan in 0.25 % steps, then bisection to 0.01 % in the
// last clean step; every evaluation uses --bytes bytes (default 3000).
//
//   uart_rate_sweep [--bytes N] [--seed N] [--rates 921600,115200,...]

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "refmodel/serial/baud_gen.hpp"
#include "refmodel/serial/uart_rx.hpp"
#include "sim/uart_line.hpp"

namespace {

constexpr double kClock = 100e6;

struct Case {
  const char* name;
  std::uint8_t parity;
  bool stop2;
  bool gaps;
};

// True when every byte came out right and unflagged.
bool clean(double baud, double err, const Case& c, int bytes, std::uint64_t seed) {
  const nf::ref::serial::UartConfig cfg{nf::ref::serial::baud_increment(baud, kClock), c.parity, c.stop2};
  nf::sim::UartLineConfig lc;
  lc.clock_hz = kClock;
  lc.baud = baud;
  lc.rate_error = err;
  lc.parity = c.parity;
  lc.stop_bits = c.stop2 ? 2 : 1;
  lc.start_clock = 7.37;
  nf::sim::UartLine line(lc, seed);
  std::uint64_t s = seed;
  std::vector<std::uint8_t> sent;
  for (int i = 0; i < bytes; ++i) {
    s = s * 6364136223846793005ULL + 1442695040888963407ULL;
    nf::sim::UartChar ch{static_cast<std::uint8_t>(s >> 56)};
    // Gaps of a random fraction of a bit move every start edge to a new phase against the ticks.
    ch.idle_bits_before = c.gaps ? static_cast<double>((s >> 20) & 1023) / 1024.0 * 2.0 : 0.0;
    line.send(ch);
    sent.push_back(ch.data);
  }
  nf::ref::serial::UartRx rx;
  std::size_t got = 0;
  const double end = line.queued_until() + 30 * line.bit_clocks();
  while (static_cast<double>(line.clock()) < end) {
    const auto& o = rx.tick(line.next(), 0, cfg);
    if (o.valid) {
      if (got >= sent.size() || o.data != sent[got] || o.frame_err || o.parity_err || o.brk) return false;
      ++got;
    }
  }
  return got == sent.size();
}

// The largest |error| of sign `sign` with every byte clean.
double limit(double baud, int sign, const Case& c, int bytes, std::uint64_t seed) {
  double good = 0, bad = -1;
  for (double e = 0.0025; e < 0.2; e += 0.0025) {
    if (!clean(baud, sign * e, c, bytes, seed)) {
      bad = e;
      break;
    }
    good = e;
  }
  if (bad < 0) return good;
  while (bad - good > 0.0001) {
    const double mid = 0.5 * (good + bad);
    (clean(baud, sign * mid, c, bytes, seed) ? good : bad) = mid;
  }
  return good;
}

}  // namespace

int main(int argc, char** argv) {
  int bytes = 3000;
  std::uint64_t seed = 1;
  std::vector<double> rates = {921600, 115200};
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--bytes") == 0 && i + 1 < argc) {
      bytes = std::atoi(argv[++i]);
    } else if (std::strcmp(argv[i], "--seed") == 0 && i + 1 < argc) {
      seed = std::strtoull(argv[++i], nullptr, 0);
    } else if (std::strcmp(argv[i], "--rates") == 0 && i + 1 < argc) {
      rates.clear();
      std::string list = argv[++i];
      for (std::size_t at = 0; at < list.size();) {
        const std::size_t comma = list.find(',', at);
        rates.push_back(std::atof(list.substr(at, comma - at).c_str()));
        at = comma == std::string::npos ? list.size() : comma + 1;
      }
    } else {
      std::fprintf(stderr, "usage: %s [--bytes N] [--seed N] [--rates 921600,115200]\n", argv[0]);
      return 2;
    }
  }
  const Case cases[] = {
      {"8N1 back to back", 0, false, false}, {"8N1 random gaps", 0, false, true}, {"8E2 back to back", 1, true, false}};
  std::printf("Sender rate error tolerated by nf_uart_rx (refmodel), %d bytes per point, seed %llu, 100 MHz clock\n",
              bytes, static_cast<unsigned long long>(seed));
  std::printf("| rate (Bd) | traffic | slow sender | fast sender |\n|---|---|---|---|\n");
  for (double baud : rates) {
    for (const Case& c : cases) {
      const double slow = limit(baud, -1, c, bytes, seed);
      const double fast = limit(baud, +1, c, bytes, seed);
      std::printf("| %.0f | %s | -%.2f %% | +%.2f %% |\n", baud, c.name, 100 * slow, 100 * fast);
      std::fflush(stdout);
    }
  }
  return 0;
}
