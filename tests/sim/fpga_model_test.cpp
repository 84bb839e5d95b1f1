// The transaction-level FPGA model driven by scripted register sequences (no firmware): frames at
// 1 kHz with their timestamps and counters, the interrupt line, read side effects, the PWM and the
// dial, the encoder, the output UART, the watchdogs, and each fault injection of the plant.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "dsp/protocol/fog_frame.hpp"
#include "dsp/protocol/gps_sentence.hpp"
#include "dsp/protocol/inclinometer_frame.hpp"
#include "dsp/protocol/nmea.hpp"
#include "refmodel/serial/frame_profile.hpp"
#include "refmodel/top/watchdog.hpp"
#include "sim/fpga_model.hpp"
#include "sim/fpga_regs.hpp"
#include "sim/plant.hpp"
#include "sim/register_file.hpp"

namespace nf::sim {
namespace {

namespace r = fpga_regs;
namespace g = nf::dsp::hal::reg;
namespace fd = g::uart::frame_data;
constexpr std::uint16_t kKick = ref::top::Watchdog::kKickValue;
constexpr std::uint16_t kExpired = g::sys::wdog_status::kExpired;
constexpr double kDeg = 3.14159265358979323846 / 180.0;

PlantConfig quiet_plant() {
  PlantConfig c;
  c.latitude_rad = 39.1 * kDeg;
  c.base.heading_rad = 30 * kDeg;
  c.base.pitch_rad = 4 * kDeg;
  c.base.roll_rad = -3 * kDeg;
  c.seed = 7;
  return c;
}

void set32(FpgaModel& f, std::uint16_t lo, std::uint32_t v) {
  f.write(lo, static_cast<std::uint16_t>(v));
  f.write(static_cast<std::uint16_t>(lo + 1), static_cast<std::uint16_t>(v >> 16));
}
std::uint32_t get32(FpgaModel& f, std::uint16_t lo) {
  const std::uint32_t l = f.read(lo);
  return l | static_cast<std::uint32_t>(f.read(static_cast<std::uint16_t>(lo + 1))) << 16;
}

// A port in frame mode with a profile.
void frame_port(FpgaModel& f, int port, const ref::FrameProfile& p) {
  using namespace r::uart;
  set32(f, addr(port, kBaudLo), r::baud_inc(p.baud));
  set32(f, addr(port, kSyncLo),
        static_cast<std::uint32_t>(p.sync[0] | p.sync[1] << 8 | p.sync[2] << 16 | p.sync[3] << 24));
  f.write(addr(port, kFrameCfg), frame_cfg(p.sync_len, p.frame_len, static_cast<unsigned>(p.checksum)));
  f.write(addr(port, kChecksumFrom), p.checksum_from);
  f.write(addr(port, kCtrl), kCtrlFrameEn);
}
void byte_port(FpgaModel& f, int port, double baud) {
  using namespace r::uart;
  set32(f, addr(port, kBaudLo), r::baud_inc(baud));
  f.write(addr(port, kCtrl), 0);
}

struct Frame {
  std::vector<std::uint8_t> bytes;
  std::uint32_t time_us = 0;
};

// Pops whole frames from a port's frame FIFO.
std::vector<Frame> drain_frames(FpgaModel& f, int port) {
  std::vector<Frame> out;
  for (;;) {
    const std::uint16_t w = f.read(r::uart::addr(port, r::uart::kFrameData));
    if (!(w & fd::kValid)) break;
    if (w & fd::kFirst) {
      out.push_back({});
      out.back().time_us = get32(f, r::uart::addr(port, r::uart::kFrameTimeLo));
    }
    if (out.empty())
      ADD_FAILURE() << "a frame word before any first word";
    else
      out.back().bytes.push_back(static_cast<std::uint8_t>(w & fd::kDataMask));
  }
  return out;
}

std::string drain_bytes(FpgaModel& f, int port) {
  std::string s;
  for (;;) {
    const std::uint16_t w = f.read(r::uart::addr(port, r::uart::kRxData));
    if (!(w & g::uart::rx_data::kValid)) break;
    s.push_back(static_cast<char>(w & g::uart::rx_data::kDataMask));
  }
  return s;
}

// Runs for `seconds`, collecting the FOG port's frames at each interrupt.
std::vector<Frame> collect_fog(FpgaModel& f, double seconds) {
  std::vector<Frame> all;
  const double end = f.time_s() + seconds;
  while (f.time_s() < end) {
    f.wait_for_interrupt(static_cast<std::uint32_t>((end - f.time_s()) * 1e6) + 1);
    f.write(r::sys::kIrqStatus, r::sys::kIrqFog);
    for (Frame& fr : drain_frames(f, r::uart::kFog)) all.push_back(std::move(fr));
  }
  return all;
}

TEST(FpgaModel, IdentityScratchAndTimeLatch) {
  Plant plant(quiet_plant());
  FpgaModel f(plant);
  EXPECT_EQ(f.read(r::sys::kId), g::sys::kIdReset);
  EXPECT_EQ(f.read(r::sys::kVersion), g::sys::kVersionReset);
  f.write(r::sys::kScratch, 0xBEEF);
  EXPECT_EQ(f.read(r::sys::kScratch), 0xBEEF);
  EXPECT_EQ(f.read(r::sys::kIrqEnable), 0);
  EXPECT_EQ(f.read(r::enc::kBase + r::enc::kSinGain), g::enc::kSinGainReset);
  EXPECT_EQ(f.read(r::pwm::kBase + r::pwm::kTop), g::pwm::kTopReset);
  // No interrupt enabled: the wait runs to its timeout and time advances by it exactly.
  EXPECT_FALSE(f.wait_for_interrupt(70'000'000));  // 70 s: past 2^16 us, so the high word counts
  EXPECT_EQ(f.clock(), 7'000'000'000ull);
  const std::uint32_t lo = f.read(r::sys::kTimeLo);
  // The high word was captured with the low word: time passing before the high read changes nothing.
  f.wait_for_interrupt(100000);
  const std::uint32_t hi = f.read(r::sys::kTimeHi);
  EXPECT_EQ(lo | hi << 16, 70'000'000u);
}

TEST(FpgaModel, FogFramesArriveAt1kHzWithTimestampsAndCounters) {
  Plant plant(quiet_plant());
  FpgaModel f(plant);
  frame_port(f, r::uart::kFog, ref::kFogProfile);
  f.write(r::sys::kIrqEnable, r::sys::kIrqFog);
  const std::vector<Frame> frames = collect_fog(f, 2.0);
  ASSERT_GE(frames.size(), 1998u);
  ASSERT_LE(frames.size(), 2000u);
  for (std::size_t i = 0; i < frames.size(); ++i) {
    const Frame& fr = frames[i];
    ASSERT_EQ(fr.bytes.size(), 19u);
    const auto d = dsp::protocol::decode_fog_frame(fr.bytes.data(), fr.bytes.size());
    ASSERT_TRUE(d.has_value()) << i;
    if (i > 0) {
      EXPECT_EQ(fr.time_us - frames[i - 1].time_us, 1000u) << i;
      EXPECT_EQ(static_cast<std::uint8_t>(d->counter -
                                          dsp::protocol::decode_fog_frame(frames[i - 1].bytes.data(), 19)->counter),
                1)
          << i;
    }
  }
  // Frame k covers [k, k+1) ms and starts fog_latency after it: the stamp is its start bit.
  const auto first = dsp::protocol::decode_fog_frame(frames[0].bytes.data(), 19);
  const double t_start = (first->counter + 1) * 1e-3 + plant.config().fog_latency_s;
  EXPECT_EQ(frames[0].time_us, static_cast<std::uint32_t>(std::llround(t_start * 1e6)));
  EXPECT_EQ(get32(f, r::uart::addr(r::uart::kFog, r::uart::kCntGoodLo)), frames.size());
  EXPECT_EQ(get32(f, r::uart::addr(r::uart::kFog, r::uart::kCntChecksumLo)), 0u);
  EXPECT_EQ(get32(f, r::uart::addr(r::uart::kFog, r::uart::kCntSkippedLo)), 0u);
  // The rate is the Earth rate on g_y at dial 0 within the gyro's (zero) error: a perfect FOG.
  double mean = 0;
  for (const Frame& fr : frames) mean += dsp::protocol::decode_fog_frame(fr.bytes.data(), 19)->rate_radps;
  mean /= static_cast<double>(frames.size());
  const double wn = 7.2921150e-5 * std::cos(39.1 * kDeg);
  EXPECT_NEAR(std::abs(mean), 0.0, wn);  // sanity: of the Earth rate's size
  EXPECT_GT(std::abs(mean), 0.1 * wn);
}

TEST(FpgaModel, InterruptLineIsStatusAndEnableAndW1cClears) {
  Plant plant(quiet_plant());
  FpgaModel f(plant);
  frame_port(f, r::uart::kFog, ref::kFogProfile);
  // Not enabled: a wait of 5 ms does not return early, but the status shows the frames.
  EXPECT_FALSE(f.wait_for_interrupt(5000));
  EXPECT_EQ(f.clock(), 500000u);
  EXPECT_TRUE(f.read(r::sys::kIrqStatus) & r::sys::kIrqFog);
  EXPECT_TRUE(f.read(r::sys::kIrqRaw) & r::sys::kIrqFog);
  EXPECT_FALSE(f.irq_line());
  f.write(r::sys::kIrqEnable, r::sys::kIrqFog);
  EXPECT_TRUE(f.irq_line());
  EXPECT_TRUE(f.wait_for_interrupt(1000));  // already high: no time passes
  EXPECT_EQ(f.clock(), 500000u);
  f.write(r::sys::kIrqStatus, r::sys::kIrqFog);
  EXPECT_FALSE(f.irq_line());
  // Raw stays high while frames wait; the sticky bit only comes back with the next frame kept.
  // The FIFO (64 words) is full with 3 frames: the frames since were dropped whole, raising nothing.
  EXPECT_TRUE(f.read(r::sys::kIrqRaw) & r::sys::kIrqFog);
  EXPECT_EQ(f.read(r::uart::addr(r::uart::kFog, r::uart::kFrameFifoCount)), 57u);
  EXPECT_EQ(f.read(r::uart::addr(r::uart::kFog, r::uart::kFrameDropCount)), 1u);
  EXPECT_FALSE(f.wait_for_interrupt(1000));
  for (int i = 0; i < 19; ++i) f.read(r::uart::addr(r::uart::kFog, r::uart::kFrameData));
  EXPECT_TRUE(f.wait_for_interrupt(2000));
  EXPECT_GT(f.clock(), 500000u);
  EXPECT_LE(f.clock(), 600000u + 100000u);
}

TEST(FpgaModel, FrameDataPopsExactlyOnce) {
  Plant plant(quiet_plant());
  FpgaModel f(plant);
  frame_port(f, r::uart::kFog, ref::kFogProfile);
  f.write(r::sys::kIrqEnable, r::sys::kIrqFog);
  ASSERT_TRUE(f.wait_for_interrupt(2000));
  const std::uint16_t fifo = f.read(r::uart::addr(r::uart::kFog, r::uart::kFrameFifoCount));
  ASSERT_EQ(fifo, 19u);
  EXPECT_EQ(f.read(r::uart::addr(r::uart::kFog, r::uart::kFrameDropCount)), 0u);
  EXPECT_TRUE(f.read(r::uart::addr(r::uart::kFog, r::uart::kStatus)) & g::uart::status::kFrameValid);
  std::vector<std::uint16_t> w;
  for (int i = 0; i < 20; ++i) w.push_back(f.read(r::uart::addr(r::uart::kFog, r::uart::kFrameData)));
  EXPECT_EQ(w[0], fd::kValid | fd::kFirst | 0xEBu);
  EXPECT_EQ(w[1], fd::kValid | 0x90u);
  EXPECT_EQ(w[18] & (fd::kValid | fd::kFirst | fd::kLast), fd::kValid | fd::kLast);
  EXPECT_EQ(w[19], 0u);  // empty: nothing popped, not valid
  EXPECT_EQ(f.read(r::uart::addr(r::uart::kFog, r::uart::kFrameFifoCount)), 0u);
  EXPECT_FALSE(f.read(r::uart::addr(r::uart::kFog, r::uart::kStatus)) & g::uart::status::kFrameValid);
  EXPECT_FALSE(f.read(r::sys::kIrqRaw) & r::sys::kIrqFog);
}

TEST(FpgaModel, InclinometerCompassAndGpsPorts) {
  PlantConfig c = quiet_plant();
  Plant plant(c);
  FpgaModel f(plant);
  frame_port(f, r::uart::kIncl, ref::kInclinometerProfile);
  byte_port(f, r::uart::kCompass, 19200);
  byte_port(f, r::uart::kGps, 9600);
  f.wait_for_interrupt(2'500'000);
  int incl = 0;
  std::vector<Frame> frames = drain_frames(f, r::uart::kIncl);
  // The frame FIFO holds 64 words: 5 frames of 12 bytes; the rest were dropped whole, counted.
  EXPECT_EQ(frames.size(), 5u);
  EXPECT_TRUE(f.read(r::uart::addr(r::uart::kIncl, r::uart::kStatus)) & g::uart::status::kFrameOverflow);
  EXPECT_EQ(f.read(r::uart::addr(r::uart::kIncl, r::uart::kFrameDropCount)) + frames.size(),
            get32(f, r::uart::addr(r::uart::kIncl, r::uart::kCntGoodLo)));
  for (const Frame& fr : frames) {
    const auto d = dsp::protocol::decode_inclinometer_frame(fr.bytes.data(), fr.bytes.size());
    ASSERT_TRUE(d.has_value());
    EXPECT_NEAR(d->pitch_rad, 4 * kDeg, 1e-6);
    EXPECT_NEAR(d->roll_rad, -3 * kDeg, 1e-6);
    ++incl;
  }
  EXPECT_GT(incl, 0);
  // The byte-mode FIFOs (16 bytes) overran: the overrun bit and count, and the gap bit on the
  // first byte after the loss.
  EXPECT_TRUE(f.read(r::uart::addr(r::uart::kCompass, r::uart::kStatus)) & g::uart::status::kOverrun);
  EXPECT_GT(f.read(r::uart::addr(r::uart::kCompass, r::uart::kOverrunCount)), 0u);
  const std::string first = drain_bytes(f, r::uart::kCompass);
  EXPECT_EQ(first.size(), 16u);
  // Read as they come: whole sentences.
  f.write(r::uart::addr(r::uart::kCompass, r::uart::kCmd), 1);
  f.write(r::sys::kIrqEnable, r::sys::kIrqCompass | r::sys::kIrqGps);
  std::string compass, gps;
  while (f.time_s() < 4.5) {
    f.wait_for_interrupt(100000);
    f.write(r::sys::kIrqStatus, r::sys::kIrqCompass | r::sys::kIrqGps);
    compass += drain_bytes(f, r::uart::kCompass);
    gps += drain_bytes(f, r::uart::kGps);
  }
  EXPECT_NE(compass.find("\r\n"), std::string::npos);
  // 030.x heading with a 1 deg bias and 0.5 deg noise, roll -3.0, pitch 4.0.
  EXPECT_NE(compass.find(",-03.0,004.0\r\n"), std::string::npos) << compass.substr(0, 60);
  EXPECT_NE(gps.find("$GPGGA,"), std::string::npos);
  EXPECT_NE(gps.find("$GPRMC,"), std::string::npos);
  EXPECT_NE(gps.find(",A,3906.0000,N,"), std::string::npos) << gps.substr(0, 200);
}

// PWM and encoder set-up as a firmware would do it.
void start_drive(FpgaModel& f) {
  f.write(r::enc::kBase + r::enc::kAmpMin, 12000);
  f.write(r::enc::kBase + r::enc::kAmpMax, 36000);
  f.write(r::enc::kBase + r::enc::kCtrl, 1);
  f.write(r::sys::kIrqEnable, r::sys::kIrqPwmPeriod);
  f.write(r::pwm::kBase + r::pwm::kCtrl, 1);
}

TEST(FpgaModel, DutyTakesEffectAtThePeriodStartAndTurnsTheDial) {
  Plant plant(quiet_plant());
  FpgaModel f(plant);
  start_drive(f);
  ASSERT_TRUE(f.wait_for_interrupt(100));
  f.write(r::sys::kIrqStatus, r::sys::kIrqPwmPeriod);
  const std::uint64_t p0 = f.clock();
  EXPECT_EQ(p0 % 5000u, 0u);
  const std::uint16_t n0 = f.read(r::pwm::kBase + r::pwm::kPeriodCount);
  // Written inside period p0: that period runs with duty 0 (both low sides: no current).
  f.write(r::pwm::kBase + r::pwm::kDuty, 300);
  ASSERT_TRUE(f.wait_for_interrupt(100));
  f.write(r::sys::kIrqStatus, r::sys::kIrqPwmPeriod);
  EXPECT_EQ(f.clock(), p0 + 5000u);
  EXPECT_EQ(f.read(r::pwm::kBase + r::pwm::kPeriodCount), static_cast<std::uint16_t>(n0 + 1));
  EXPECT_EQ(plant.dial_at(f.time_s()), plant.config().initial_dial_rad);
  // The next period has the duty: current flows, and over 0.2 s the dial turns (positive duty:
  // positive eta), the gates still on.
  for (int i = 0; i < 4000; ++i) {
    f.wait_for_interrupt(100);
    f.write(r::sys::kIrqStatus, r::sys::kIrqPwmPeriod);
    f.write(r::pwm::kBase + r::pwm::kDuty, 300);
  }
  EXPECT_GT(plant.dial_rad(), 5 * kDeg);
  EXPECT_LT(plant.dial_rad(), 90 * kDeg);
  // The encoder's count follows the dial: 2^16 per line, 2048 lines.
  const auto pos = static_cast<std::int32_t>(get32(f, r::enc::kBase + r::enc::kPositionLo));
  const double counts_per_rad = 2048.0 * 65536.0 / (2 * 3.14159265358979323846);
  // The count's origin is the first sample's phase; compare the change from a fresh count.
  EXPECT_FALSE(f.read(r::enc::kBase + r::enc::kStatus) & 6u);  // no amplitude or overspeed fault
  const double phase0_counts = plant.config().initial_dial_rad * counts_per_rad;
  // The count is the sample at the last period start; the dial has moved on for that long since.
  EXPECT_NEAR((pos - phase0_counts) / counts_per_rad, plant.dial_at(f.time_s()), 0.01 * kDeg);
  // Off: the gates off from the write (the period integrated again); the dial coasts to rest and
  // the encoder is still sampled while it moves.
  f.write(r::pwm::kBase + r::pwm::kCtrl, 0);
  f.write(r::sys::kIrqEnable, 0);
  f.wait_for_interrupt(2'000'000);
  EXPECT_TRUE(plant.motor_at_rest());
  namespace es = g::enc::status;
  auto sample_count = [&f] {
    return static_cast<std::uint8_t>(
        regfile::field(f.read(r::enc::kBase + r::enc::kStatus), es::kSampleCountMask, es::kSampleCountShift));
  };
  const std::uint8_t count_before = sample_count();
  f.wait_for_interrupt(1000);  // 20 conversions at rest, counted lazily
  const std::uint8_t count_after = sample_count();
  EXPECT_EQ(static_cast<std::uint8_t>(count_after - count_before), 20);
  const auto pos2 = static_cast<std::int32_t>(get32(f, r::enc::kBase + r::enc::kPositionLo));
  EXPECT_NEAR((pos2 - phase0_counts) / counts_per_rad, plant.dial_rad(), 0.01 * kDeg);
}

// Enable falling inside a period: the period is integrated again with the gates off from that
// clock, so the current at the period's end is the smaller the earlier the write.
TEST(FpgaModel, EnableFallingInsideAPeriodTurnsTheGatesOffFromThere) {
  auto current_after = [](int write_us) {
    Plant plant(quiet_plant());
    FpgaModel f(plant);
    start_drive(f);
    f.wait_for_interrupt(100);
    f.write(r::sys::kIrqStatus, r::sys::kIrqPwmPeriod);
    f.write(r::pwm::kBase + r::pwm::kDuty, 2000);
    f.wait_for_interrupt(100);  // the period with the duty starts
    f.write(r::sys::kIrqStatus, r::sys::kIrqPwmPeriod);
    const std::uint64_t p = f.clock();
    if (write_us >= 0) {
      f.wait_for_interrupt(static_cast<std::uint32_t>(write_us));
      EXPECT_EQ(f.clock(), p + static_cast<std::uint64_t>(write_us) * 100u);
      f.write(r::pwm::kBase + r::pwm::kCtrl, 0);
    }
    EXPECT_NEAR(plant.motor_time_s(), (p + 5000u) * 1e-8, 1e-12);  // integrated to the period's end
    return plant.current_a();
  };
  const double none = current_after(-1), late = current_after(40), early = current_after(10);
  EXPECT_GT(none, 0.1);
  EXPECT_LT(late, none);
  EXPECT_LT(early, late);
}

TEST(FpgaModel, TransmitterDrainsAtTheLineRate) {
  Plant plant(quiet_plant());
  FpgaModel f(plant);
  set32(f, r::tx::kBaudLo, r::baud_inc(115200));
  f.write(r::sys::kIrqEnable, r::sys::kIrqTxEmpty);
  const std::string text = "$HEHDT,123.4,T*00\r\n";
  for (char ch : text) f.write(r::tx::kData, static_cast<std::uint8_t>(ch));
  EXPECT_EQ(f.read(r::tx::kStatus) & 0xFFu, 128u - (text.size() - 1));
  EXPECT_TRUE(f.read(r::tx::kStatus) & g::tx::status::kBusy);
  // Half the time: about half the bytes.
  const double byte_s = 10.0 / 115200.0;
  f.write(r::sys::kIrqStatus, r::sys::kIrqTxEmpty);
  f.wait_for_interrupt(static_cast<std::uint32_t>(byte_s * 1e6 * 9.5));
  EXPECT_EQ(f.host_received().size(), 9u);
  // The FIFO runs empty when the last byte goes onto the line; the line finishes one byte later.
  ASSERT_TRUE(f.wait_for_interrupt(10000));
  EXPECT_NEAR(f.time_s(), byte_s * (text.size() - 1), 2e-7);
  f.write(r::sys::kIrqStatus, r::sys::kIrqTxEmpty);
  f.wait_for_interrupt(static_cast<std::uint32_t>(byte_s * 1e6) + 1);
  EXPECT_EQ(f.host_received(), text);
  EXPECT_TRUE(f.read(r::tx::kStatus) & g::tx::status::kEmpty);
  EXPECT_FALSE(f.read(r::tx::kStatus) & g::tx::status::kBusy);
}

TEST(FpgaModel, HostLineReachesTheHostPort) {
  Plant plant(quiet_plant());
  FpgaModel f(plant);
  byte_port(f, r::uart::kHost, 115200);
  f.write(r::sys::kIrqEnable, r::sys::kIrqHost);
  f.host_send("$NFSEEK*00\r\n");
  std::string got;
  while (got.size() < 12 && f.time_s() < 0.1) {
    f.wait_for_interrupt(10000);
    f.write(r::sys::kIrqStatus, r::sys::kIrqHost);
    got += drain_bytes(f, r::uart::kHost);
  }
  EXPECT_EQ(got, "$NFSEEK*00\r\n");
  EXPECT_NEAR(f.time_s(), 11.95 * 10 / 115200.0, 1e-5);
}

TEST(FpgaModel, WatchdogsTurnTheGatesOffAndRaiseTheFault) {
  Plant plant(quiet_plant());
  FpgaModel f(plant);
  f.write(r::sys::kWdogTimeout, 5);
  f.write(r::sys::kIrqEnable, r::sys::kIrqFault);
  EXPECT_TRUE(f.wait_for_interrupt(10000));
  EXPECT_EQ(f.clock(), 500000u);
  EXPECT_EQ(f.read(r::sys::kWdogStatus), kExpired);
  // The bit is set again while the watchdog stays expired: only a kick ends that.
  f.write(r::sys::kWdogStatus, kExpired);
  EXPECT_EQ(f.read(r::sys::kWdogStatus), kExpired);
  f.write(r::sys::kWdogKick, 0x1234);  // not the key: ignored
  f.write(r::sys::kWdogStatus, kExpired);
  EXPECT_EQ(f.read(r::sys::kWdogStatus), kExpired);
  f.write(r::sys::kWdogKick, kKick);
  f.write(r::sys::kWdogStatus, kExpired);
  EXPECT_EQ(f.read(r::sys::kWdogStatus), 0u);
  f.write(r::sys::kIrqStatus, r::sys::kIrqFault);
  for (int i = 0; i < 10; ++i) {
    EXPECT_FALSE(f.wait_for_interrupt(4000));
    f.write(r::sys::kWdogKick, kKick);
  }
  f.write(r::sys::kWdogTimeout, 0);
  // The PWM watchdog: 4 periods without a duty write.
  f.write(r::pwm::kBase + r::pwm::kWatchdog, 4);
  f.write(r::pwm::kBase + r::pwm::kDuty, 0);
  const std::uint64_t t0 = f.clock();
  ASSERT_TRUE(f.wait_for_interrupt(10000));
  EXPECT_LE(f.clock() - t0, 5u * 5000u);
  EXPECT_GE(f.clock() - t0, 3u * 5000u);
  EXPECT_EQ(f.read(r::pwm::kBase + r::pwm::kStatus), 2u);
  f.write(r::pwm::kBase + r::pwm::kCmd, 1);
  EXPECT_EQ(f.read(r::pwm::kBase + r::pwm::kStatus), 0u);
}

// ---- Fault injections

TEST(FpgaModel, GyroFramesStopAndStatusGoesBad) {
  PlantConfig c = quiet_plant();
  c.faults.gyro_status_bad_s = 0.1;
  c.faults.gyro_frames_stop_s = 0.2;
  Plant plant(c);
  FpgaModel f(plant);
  frame_port(f, r::uart::kFog, ref::kFogProfile);
  f.write(r::sys::kIrqEnable, r::sys::kIrqFog);
  const std::vector<Frame> frames = collect_fog(f, 0.5);
  ASSERT_FALSE(frames.empty());
  EXPECT_LT(frames.back().time_us, 200000u);
  EXPECT_GT(frames.back().time_us, 198000u);
  for (const Frame& fr : frames) {
    const auto d = dsp::protocol::decode_fog_frame(fr.bytes.data(), 19);
    EXPECT_EQ(d->status, fr.time_us >= 100000u ? 0x05 : 0x07) << fr.time_us;
  }
}

TEST(FpgaModel, DroppedFogFramesShowAsCounterGaps) {
  PlantConfig c = quiet_plant();
  c.faults.fog_drop_probability = 0.1;
  Plant plant(c);
  FpgaModel f(plant);
  frame_port(f, r::uart::kFog, ref::kFogProfile);
  f.write(r::sys::kIrqEnable, r::sys::kIrqFog);
  const std::vector<Frame> frames = collect_fog(f, 1.0);
  int missing = 0;
  for (std::size_t i = 1; i < frames.size(); ++i) {
    const int gap = static_cast<std::uint8_t>(frames[i].bytes[17] - frames[i - 1].bytes[17]) - 1;
    missing += gap;
    EXPECT_EQ(frames[i].time_us - frames[i - 1].time_us, 1000u * static_cast<unsigned>(gap + 1));
  }
  EXPECT_GT(missing, 60);
  EXPECT_LT(missing, 140);
}

TEST(FpgaModel, InclinometerGoesSilent) {
  PlantConfig c = quiet_plant();
  c.faults.inclinometer_silent_s = 0.3;
  Plant plant(c);
  FpgaModel f(plant);
  frame_port(f, r::uart::kIncl, ref::kInclinometerProfile);
  f.write(r::sys::kIrqEnable, r::sys::kIrqIncl);
  std::vector<Frame> all;
  while (f.time_s() < 1.0) {
    f.wait_for_interrupt(100000);
    f.write(r::sys::kIrqStatus, r::sys::kIrqIncl);
    for (Frame& fr : drain_frames(f, r::uart::kIncl)) all.push_back(fr);
  }
  ASSERT_EQ(all.size(), 15u);  // readings at 0, 20, ..., 280 ms
  EXPECT_LT(all.back().time_us, 300000u);
}

TEST(FpgaModel, EncoderWireOpenRaisesTheAmplitudeFault) {
  PlantConfig c = quiet_plant();
  c.faults.encoder_open_s = 0.25;
  Plant plant(c);
  FpgaModel f(plant);
  f.write(r::enc::kBase + r::enc::kAmpMin, 12000);
  f.write(r::enc::kBase + r::enc::kAmpMax, 36000);
  f.write(r::enc::kBase + r::enc::kCtrl, 1);
  f.write(r::sys::kIrqEnable, r::sys::kIrqFault);
  // At rest and without the PWM the conversions are lazy, but the fault time is an event.
  ASSERT_TRUE(f.wait_for_interrupt(1'000'000));
  EXPECT_NEAR(f.time_s(), 0.25, 1e-4);
  EXPECT_TRUE(f.read(r::enc::kBase + r::enc::kStatus) & 2u);
  EXPECT_TRUE(f.read(r::sys::kIrqRaw) & r::sys::kIrqFault);
}

TEST(FpgaModel, JammedDialDoesNotTurn) {
  PlantConfig c = quiet_plant();
  c.faults.dial_jammed_s = 0.0;
  Plant plant(c);
  FpgaModel f(plant);
  start_drive(f);
  for (int i = 0; i < 4000; ++i) {
    f.wait_for_interrupt(100);
    f.write(r::sys::kIrqStatus, r::sys::kIrqPwmPeriod);
    f.write(r::pwm::kBase + r::pwm::kDuty, 1500);
  }
  EXPECT_EQ(plant.dial_rad(), c.initial_dial_rad);
}

TEST(FpgaModel, GpsNeverFixes) {
  PlantConfig c = quiet_plant();
  c.faults.gps_never_fixes = true;
  Plant plant(c);
  FpgaModel f(plant);
  byte_port(f, r::uart::kGps, 9600);
  f.write(r::sys::kIrqEnable, r::sys::kIrqGps);
  std::string gps;
  while (f.time_s() < 3.5) {
    f.wait_for_interrupt(100000);
    f.write(r::sys::kIrqStatus, r::sys::kIrqGps);
    gps += drain_bytes(f, r::uart::kGps);
  }
  EXPECT_NE(gps.find("$GPRMC,"), std::string::npos);
  EXPECT_EQ(gps.find(",A,"), std::string::npos);
  EXPECT_NE(gps.find(",V,"), std::string::npos);
}

// A receiver whose GGA with a fix has exactly `length` characters at the plant's site: the RTK
// rover's, with a field of digits after the station id.
GpsReceiverSpec gga_of_length(const PlantConfig& c, std::size_t length) {
  GpsReceiverSpec r = *gps_receiver_preset("high_precision");
  const std::size_t base = encode_gga(r, c.latitude_rad, c.longitude_rad, 0.0, r.fix_quality, c.altitude_m).size();
  r.dgps += "," + std::string(length - base - 1, '9');
  return r;
}

// The GPS port in byte mode for `seconds`, its interrupt served `delay_us` after it rises (0: at
// once; < 0: not at all, the port drained every 100 ms as the firmware's sweep does). Returns what
// was read; `most` is the most bytes the FIFO held when the reader came.
std::string read_gps(FpgaModel& f, double seconds, int delay_us, unsigned& most) {
  byte_port(f, r::uart::kGps, 9600);
  const std::uint16_t irq = delay_us < 0 ? 0 : r::sys::kIrqGps;
  f.write(r::sys::kIrqEnable, irq);
  std::string text;
  most = 0;
  while (f.time_s() < seconds) {
    f.wait_for_interrupt(100000);
    if (delay_us > 0 && (f.read(r::sys::kIrqStatus) & irq) != 0) {
      f.write(r::sys::kIrqEnable, 0);  // a poll busy elsewhere: the line stays up, nobody reads
      f.wait_for_interrupt(static_cast<std::uint32_t>(delay_us));
      f.write(r::sys::kIrqEnable, irq);
    }
    f.write(r::sys::kIrqStatus, r::sys::kIrqGps);  // acknowledged before draining, as the firmware does
    most = std::max(most, static_cast<unsigned>(f.read(r::uart::addr(r::uart::kGps, r::uart::kStatus)) & 0x3Fu));
    text += drain_bytes(f, r::uart::kGps);
  }
  return text;
}

TEST(FpgaModel, GpsPortLosesNothingOfTheLongestSentenceWhenItsInterruptIsServed) {
  PlantConfig c = quiet_plant();
  c.gps_first_fix_s = 0.0;
  c.gps_receiver = gga_of_length(c, dsp::protocol::kNmeaMaxLength);
  const std::string one = encode_gga(c.gps_receiver, c.latitude_rad, c.longitude_rad, 0.0, 5, c.altitude_m);
  ASSERT_EQ(one.size(), 102u);
  // 102 bytes at 9600 baud last 106 ms; the 16-byte FIFO fills in 16.7 ms.
  for (int delay_us : {0, 16000}) {
    Plant plant(c);
    FpgaModel f(plant);
    unsigned most = 0;
    const std::string text = read_gps(f, 3.5, delay_us, most);
    EXPECT_EQ(f.read(r::uart::addr(r::uart::kGps, r::uart::kOverrunCount)), 0u) << delay_us;
    EXPECT_LE(most, delay_us == 0 ? 1u : 16u) << delay_us;
    std::size_t lines = 0;
    for (std::size_t at = 0; (at = text.find('$', at)) != std::string::npos; at += one.size(), ++lines) {
      const std::string line = text.substr(at, one.size());
      ASSERT_EQ(line.size(), one.size()) << delay_us;
      EXPECT_EQ(line.substr(line.size() - 2), "\r\n") << delay_us;
      const auto fix = dsp::protocol::decode_gps_sentence(line);
      ASSERT_TRUE(fix) << delay_us << ": " << fix.error().field << " " << fix.error().message;
      EXPECT_TRUE(fix->valid);
    }
    EXPECT_EQ(lines, 4u) << delay_us;  // at 0.1, 1.1, 2.1 and 3.1 s
    EXPECT_EQ(text.size(), lines * one.size()) << delay_us;
  }
  // Served later than 16 byte times, or left to the 100 ms sweep, the FIFO overruns.
  for (int delay_us : {17000, -1}) {
    Plant plant(c);
    FpgaModel f(plant);
    unsigned most = 0;
    const std::string text = read_gps(f, 3.5, delay_us, most);
    EXPECT_GT(f.read(r::uart::addr(r::uart::kGps, r::uart::kOverrunCount)), 0u) << delay_us;
    EXPECT_EQ(most, 16u) << delay_us;
    EXPECT_LT(text.size(), 4 * one.size()) << delay_us;
  }
}

TEST(FpgaModel, BaseBumpShowsInTheInclinometerAndTheGyro) {
  PlantConfig c = quiet_plant();
  c.faults.bump = BaseBump{0.5, 0.0, 0.0, 0.2 * kDeg, 0.05, 0.0};
  Plant plant(c);
  FpgaModel f(plant);
  frame_port(f, r::uart::kFog, ref::kFogProfile);
  frame_port(f, r::uart::kIncl, ref::kInclinometerProfile);
  f.write(r::sys::kIrqEnable, r::sys::kIrqFog | r::sys::kIrqIncl);
  double peak = 0;
  std::vector<double> roll;
  while (f.time_s() < 1.0) {
    f.wait_for_interrupt(100000);
    f.write(r::sys::kIrqStatus, r::sys::kIrqFog | r::sys::kIrqIncl);
    for (const Frame& fr : drain_frames(f, r::uart::kFog))
      peak = std::max(peak, std::abs(dsp::protocol::decode_fog_frame(fr.bytes.data(), 19)->rate_radps));
    for (const Frame& fr : drain_frames(f, r::uart::kIncl))
      roll.push_back(dsp::protocol::decode_inclinometer_frame(fr.bytes.data(), 12)->roll_rad);
  }
  ASSERT_GE(roll.size(), 45u);
  EXPECT_NEAR(roll.front(), -3 * kDeg, 1e-6);
  EXPECT_NEAR(roll.back(), -2.8 * kDeg, 1e-6);
  // A raised-cosine 0.2 deg roll step in 50 ms peaks at pi/2 * 0.2 deg / 0.05 s = 6.28 deg/s about
  // body y, which g_y is at dial 0 (a 1-ms mean: within 0.1 %).
  EXPECT_NEAR(peak, 3.14159265358979323846 / 2 * 0.2 * kDeg / 0.05, 0.01 * kDeg);
}

TEST(FpgaModel, IsDeterministic) {
  auto run = [] {
    PlantConfig c = quiet_plant();
    c.gyro = *gyro_preset("f120h-m");
    Plant plant(c);
    FpgaModel f(plant);
    frame_port(f, r::uart::kFog, ref::kFogProfile);
    f.write(r::sys::kIrqEnable, r::sys::kIrqFog);
    std::vector<std::uint8_t> all;
    for (const Frame& fr : collect_fog(f, 0.3)) all.insert(all.end(), fr.bytes.begin(), fr.bytes.end());
    return all;
  };
  EXPECT_EQ(run(), run());
}

}  // namespace
}  // namespace nf::sim
