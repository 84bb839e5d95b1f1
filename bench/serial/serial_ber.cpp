// Frames lost and false frames accepted at a bit error rate, per frame profile: line waveforms with
// each bit of every character inverted with probability --ber (default 1e-3), through the receive
// port model nf::ref::serial::SerialPort (UART -> FIFO -> frame assembler; the RTL matches it bit
// for bit). Frames carry a sequence number and random payload, sealed by the profile; a frame out
// is genuine if its bytes equal a frame sent, false otherwise. Profiles: the FOG's (sum mod 255),
// the inclinometer's (XOR), and the FOG's frame with the other checksum kinds (sum mod 256,
// CRC-16/CCITT-FALSE, CRC-32/MPEG-2). Traffic: frames back to back, and with two idle characters
// between frames. The line runs at --baud (default 2 Mbaud at 100 MHz: the sampling works in
// ticks of the bit, so the ratio does not change what bit errors do, and the run is fast).
//
//   serial_ber [--frames N] [--ber P] [--baud B] [--seed N]

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <set>
#include <vector>

#include "refmodel/serial/baud_gen.hpp"
#include "refmodel/serial/frame_profile.hpp"
#include "refmodel/serial/serial_port.hpp"
#include "sim/sensor_frames.hpp"
#include "sim/uart_line.hpp"

namespace {

using nf::ref::ChecksumKind;
using nf::ref::FrameProfile;

constexpr FrameProfile kFogSum256{"fog-sum256", {0xEB, 0x90, 0, 0}, 2, 19, ChecksumKind::Sum256, 0, 921600};
constexpr FrameProfile kFogCrc16{"fog-crc16", {0xEB, 0x90, 0, 0}, 2, 20, ChecksumKind::Crc16Ccitt, 0, 921600};
constexpr FrameProfile kFogCrc32{"fog-crc32", {0xEB, 0x90, 0, 0}, 2, 22, ChecksumKind::Crc32Mpeg2, 0, 921600};

struct Result {
  std::uint64_t sent = 0, genuine = 0, false_frames = 0, checksum_errors = 0, line_errors = 0, bit_errors = 0;
};

Result run(const FrameProfile& p, std::uint64_t frames, double ber, double baud, double gap_chars, std::uint64_t seed) {
  nf::ref::serial::SerialPortConfig cfg;
  cfg.uart = nf::ref::serial::UartConfig{nf::ref::serial::baud_increment(baud, 100e6), 0, false};
  cfg.frame_en = true;
  cfg.frame = nf::ref::serial::FrameAsmConfig::from(p);
  nf::sim::UartLineConfig lc;
  lc.baud = baud;
  lc.start_clock = 10;
  nf::sim::UartLine line(lc, seed);
  line.set_bit_error_rate(ber);
  nf::ref::serial::SerialPort port;
  std::set<std::vector<std::uint8_t>> sent;  // every frame sent (unique: a sequence number inside)
  std::uint64_t rng = seed * 0x9E3779B97F4A7C15ULL + 1;
  auto next = [&] {
    rng ^= rng << 13;
    rng ^= rng >> 7;
    rng ^= rng << 17;
    return rng;
  };
  Result r;
  std::uint64_t n = 0;
  std::vector<std::uint8_t> out;
  std::uint64_t t = 0;
  while (n < frames || static_cast<double>(line.clock()) < line.queued_until() + 40 * line.bit_clocks()) {
    while (n < frames && line.queued_until() < static_cast<double>(line.clock()) + 200 * line.bit_clocks()) {
      std::vector<std::uint8_t> f(p.frame_len);
      for (auto& b : f) b = static_cast<std::uint8_t>(next());
      for (int i = 0; i < 4; ++i) f[p.sync_len + static_cast<std::size_t>(i)] = static_cast<std::uint8_t>(n >> (8 * i));
      nf::sim::seal_frame(f.data(), p);
      sent.insert(f);
      line.idle(gap_chars * 10);
      for (auto b : f) line.send(b);
      ++n;
    }
    nf::ref::serial::SerialPortInput in;
    in.rxd = line.next();
    in.time_us = static_cast<std::uint32_t>(++t / 100);
    const auto& o = port.tick(in, cfg);
    if (o.frame.valid) {
      if (o.frame.first) out.clear();
      out.push_back(o.frame.data);
      if (o.frame.last) (sent.count(out) != 0 ? r.genuine : r.false_frames) += 1;
    }
    for (auto& s : line.sent()) r.bit_errors += static_cast<std::uint64_t>(s.bit_errors);
    line.sent().clear();
  }
  r.sent = frames;
  r.checksum_errors = port.output().frame.checksum_errors;
  r.line_errors = port.output().frame.line_errors;
  return r;
}

}  // namespace

int main(int argc, char** argv) {
  std::uint64_t frames = 100000, seed = 1;
  double ber = 1e-3, baud = 2e6;
  for (int i = 1; i + 1 < argc; i += 2) {
    if (std::strcmp(argv[i], "--frames") == 0)
      frames = std::strtoull(argv[i + 1], nullptr, 0);
    else if (std::strcmp(argv[i], "--ber") == 0)
      ber = std::atof(argv[i + 1]);
    else if (std::strcmp(argv[i], "--baud") == 0)
      baud = std::atof(argv[i + 1]);
    else if (std::strcmp(argv[i], "--seed") == 0)
      seed = std::strtoull(argv[i + 1], nullptr, 0);
    else {
      std::fprintf(stderr, "usage: %s [--frames N] [--ber P] [--baud B] [--seed N]\n", argv[0]);
      return 2;
    }
  }
  std::printf("Frames at BER %g through the receive port model, %llu frames per row, %.0f Bd at 100 MHz, seed %llu\n",
              ber, static_cast<unsigned long long>(frames), baud, static_cast<unsigned long long>(seed));
  std::printf(
      "| profile | checksum | traffic | bits inverted | frames lost | lost (%%) | false frames | checksum errors | "
      "line errors |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|\n");
  const char* kinds[] = {"sum mod 256", "sum mod 255", "XOR", "CRC-16", "CRC-32"};
  for (const FrameProfile* p :
       {&nf::ref::kFogProfile, &nf::ref::kInclinometerProfile, &kFogSum256, &kFogCrc16, &kFogCrc32}) {
    for (double gap : {0.0, 2.0}) {
      const Result r = run(*p, frames, ber, baud, gap, seed);
      const std::uint64_t lost = r.sent - r.genuine;
      std::printf("| %s (%u B) | %s | %s | %llu | %llu | %.2f | %llu | %llu | %llu |\n", p->name, p->frame_len,
                  kinds[static_cast<int>(p->checksum)], gap == 0 ? "back to back" : "2 idle chars",
                  static_cast<unsigned long long>(r.bit_errors), static_cast<unsigned long long>(lost),
                  100.0 * static_cast<double>(lost) / static_cast<double>(r.sent),
                  static_cast<unsigned long long>(r.false_frames), static_cast<unsigned long long>(r.checksum_errors),
                  static_cast<unsigned long long>(r.line_errors));
      std::fflush(stdout);
    }
  }
  return 0;
}
