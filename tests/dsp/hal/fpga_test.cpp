// The FPGA driver against the fake register file: the ports programmed from the frame profiles,
// whole frames popped with their time, malformed words discarded, 32-bit reads low word first,
// w1c interrupts, the transmit queue under the FIFO's back-pressure, the encoder and PWM registers,
// the counters; and the board's MmioBus over an array standing in for the EMIF window.

#include "dsp/hal/fpga.hpp"

#include <gtest/gtest.h>

#include <array>
#include <string>
#include <vector>

#include "dsp/hal/mmio_bus.hpp"
#include "refmodel/serial/baud_gen.hpp"
#include "tests/dsp/hal/fake_fpga.hpp"

namespace nf::dsp::hal {
namespace {

using nf::testing::FakeFpga;
using nf::testing::FakeScenario;

using nf::sim::regfile::place;
using UartPort = reg::uart::Port;

std::uint32_t reg32(const FakeFpga& f, std::uint16_t lo) {
  return f.reg(lo) | (static_cast<std::uint32_t>(f.reg(static_cast<std::uint16_t>(lo + 1))) << 16);
}
std::uint16_t uart(UartPort p, std::uint16_t offset) { return reg::uart::addr(p, offset); }
// frame_cfg as the profile's sync length, frame length and checksum kind fill it.
std::uint16_t frame_cfg(unsigned sync_len, unsigned frame_len, unsigned checksum) {
  namespace f = reg::uart::frame_cfg;
  return static_cast<std::uint16_t>(place(sync_len, f::kSyncLenMask, f::kSyncLenShift) |
                                    place(frame_len, f::kFrameLenMask, f::kFrameLenShift) |
                                    place(checksum, f::kChecksumMask, f::kChecksumShift));
}

TEST(Fpga, ProgramsThePortsFromTheFrameProfiles) {
  FakeFpga fake;
  Fpga fpga(fake);
  fpga.configure_instrument_ports();
  namespace u = reg::uart;
  // FOG: frame mode 8N1, EB 90, 2 sync bytes, 19 bytes, sum mod 255 (kind 1), 921600.
  EXPECT_EQ(fake.reg(uart(UartPort::kFog, u::kCtrl)), u::ctrl::kFrameEn);
  EXPECT_EQ(reg32(fake, uart(UartPort::kFog, u::kSyncLo)), 0x90EBu);
  EXPECT_EQ(fake.reg(uart(UartPort::kFog, u::kFrameCfg)), frame_cfg(2, 19, 1));
  EXPECT_EQ(fake.reg(uart(UartPort::kFog, u::kChecksumFrom)), 0);
  EXPECT_EQ(reg32(fake, uart(UartPort::kFog, u::kBaudLo)), ref::serial::baud_increment(921600, kFpgaClockHz));
  // Inclinometer: 55 AA, 12 bytes, XOR (kind 2), 115200.
  EXPECT_EQ(fake.reg(uart(UartPort::kIncl, u::kCtrl)), u::ctrl::kFrameEn);
  EXPECT_EQ(reg32(fake, uart(UartPort::kIncl, u::kSyncLo)), 0xAA55u);
  EXPECT_EQ(fake.reg(uart(UartPort::kIncl, u::kFrameCfg)), frame_cfg(2, 12, 2));
  EXPECT_EQ(reg32(fake, uart(UartPort::kIncl, u::kBaudLo)), ref::serial::baud_increment(115200, kFpgaClockHz));
  // Compass 19200, GPS 9600, host 115200: byte mode (the increments at 100 MHz, worked by hand).
  EXPECT_EQ(fake.reg(uart(UartPort::kCompass, u::kCtrl)), 0);
  EXPECT_EQ(reg32(fake, uart(UartPort::kCompass, u::kBaudLo)), 51540u);
  EXPECT_EQ(reg32(fake, uart(UartPort::kGps, u::kBaudLo)), 25770u);
  EXPECT_EQ(fake.reg(uart(UartPort::kHost, u::kCtrl)), 0);
  EXPECT_EQ(reg32(fake, uart(UartPort::kHost, u::kBaudLo)), 309238u);
  // Output UART 115200 8N1.
  EXPECT_EQ(reg32(fake, reg::tx::addr(reg::tx::kBaudLo)), 309238u);
  EXPECT_EQ(fake.reg(reg::tx::addr(reg::tx::kCtrl)), 0);
}

TEST(Fpga, PopsWholeFramesWithTheirTime) {
  FakeFpga fake;
  Fpga fpga(fake);
  const std::vector<std::uint8_t> a{0xEB, 0x90, 1, 2, 3}, b{0x55, 0xAA, 9};
  fake.push_frame(0, a, 0x12345678u);
  fake.push_frame(0, b, 0x00010002u);
  const auto f1 = fpga.pop_frame(Port::kFog);
  ASSERT_TRUE(f1);
  EXPECT_EQ(std::vector<std::uint8_t>(f1->bytes.begin(), f1->bytes.begin() + static_cast<long>(f1->size)), a);
  EXPECT_EQ(f1->time_us, 0x12345678u);
  const auto f2 = fpga.pop_frame(Port::kFog);
  ASSERT_TRUE(f2);
  EXPECT_EQ(std::vector<std::uint8_t>(f2->bytes.begin(), f2->bytes.begin() + static_cast<long>(f2->size)), b);
  EXPECT_EQ(f2->time_us, 0x00010002u);
  EXPECT_FALSE(fpga.pop_frame(Port::kFog));
  EXPECT_EQ(fpga.malformed_frames(), 0u);
}

TEST(Fpga, DiscardsWordsThatDoNotMakeAFrame) {
  FakeFpga fake;
  Fpga fpga(fake);
  // A word without a first mark, then a frame cut short by a new first word, then a whole frame.
  namespace fd = reg::uart::frame_data;
  fake.push_frame_words(0, {fd::kValid | 0x11, fd::kValid | fd::kFirst | 0x01, fd::kValid | 0x02}, 7);
  fake.push_frame(0, {0xAA, 0xBB}, 9);
  const auto f = fpga.pop_frame(Port::kFog);
  ASSERT_TRUE(f);
  EXPECT_EQ(f->size, 2u);
  EXPECT_EQ(f->bytes[0], 0xAA);
  EXPECT_EQ(f->time_us, 9u);
  EXPECT_EQ(fpga.malformed_frames(), 2u);
}

TEST(Fpga, ReadsTheTimeLowWordFirst) {
  FakeFpga fake;
  Fpga fpga(fake);
  fake.set_time_us(0x0001FFFFu);
  EXPECT_EQ(fpga.time_us(), 0x0001FFFFu);
  fake.set_time_us(0xFFFF0001u);
  EXPECT_EQ(fpga.time_us(), 0xFFFF0001u);
}

TEST(Fpga, AcknowledgesInterruptsByWritingOnes) {
  FakeScenario sc;
  sc.compass = sc.gps = false;
  FakeFpga fake(sc);
  Fpga fpga(fake);
  fpga.irq_enable(reg::sys::irq_status::kFog);
  EXPECT_TRUE(fake.wait_for_interrupt(5000));  // the first FOG frame at 1 ms
  const std::uint16_t st = fpga.irq_status();
  EXPECT_NE(st & reg::sys::irq_status::kFog, 0);
  fpga.irq_ack(st);
  EXPECT_EQ(fpga.irq_status() & reg::sys::irq_status::kFog, 0);
  EXPECT_FALSE(fake.irq_line());
  fpga.irq_set_enabled(reg::sys::irq_status::kPwmPeriod, true);
  EXPECT_EQ(fake.reg(reg::sys::addr(reg::sys::kIrqEnable)),
            reg::sys::irq_status::kFog | reg::sys::irq_status::kPwmPeriod);
  fpga.irq_set_enabled(reg::sys::irq_status::kFog, false);
  EXPECT_EQ(fake.reg(reg::sys::addr(reg::sys::kIrqEnable)), reg::sys::irq_status::kPwmPeriod);
}

TEST(Fpga, TransmitQueueNeverOverflowsTheFifo) {
  FakeScenario sc;
  sc.compass = sc.gps = false;
  FakeFpga fake(sc);
  Fpga fpga(fake);
  fpga.configure_tx(115200);
  std::string text;
  for (int i = 0; i < 10; ++i) text += "$PNSKPRG,DWELL," + std::to_string(i) + ",4,55*00\r\n";
  fpga.write_tx(text);
  EXPECT_EQ(fpga.tx_pending(), text.size() - fake.tx_fifo_depth());  // what fitted went at once
  for (int step = 0; step < 10000 && (fpga.tx_pending() > 0 || fake.tx_output().size() < text.size()); ++step) {
    fake.advance_us(100);
    fpga.flush_tx();
  }
  EXPECT_EQ(fake.tx_output(), text);
  EXPECT_EQ(fake.tx_overflows(), 0u);
  EXPECT_EQ(fpga.tx_dropped(), 0u);
}

TEST(Fpga, TransmitQueueDropsWholeSentencesBeyondItsCapacity) {
  FakeFpga fake;
  Fpga fpga(fake);
  const std::string big(Fpga::kTxQueueCapacity - 100, 'x');
  fpga.write_tx(big);
  fpga.write_tx(std::string(200, 'y'));  // no room: dropped whole
  EXPECT_EQ(fpga.tx_dropped(), 1u);
  EXPECT_EQ(fpga.tx_pending(), big.size() - fake.tx_fifo_depth());
  EXPECT_EQ(fake.tx_overflows(), 0u);
}

TEST(Fpga, ReadsTheEncoderPositionAsOneSignedValue) {
  FakeScenario sc;
  sc.encoder_offset = -5;  // across the word boundary: 0xFFFFFFFB
  sc.initial_dial_rad = 0.0;
  FakeFpga fake(sc);
  Fpga fpga(fake);
  EXPECT_EQ(fpga.encoder_position(), -5);
  const EncoderReading r = fpga.read_encoder();
  EXPECT_EQ(r.position, -5);
  EXPECT_EQ(r.magnitude, 24000);
  EXPECT_FALSE(r.fault());
}

TEST(Fpga, ProgramsThePwmAndTheEncoder) {
  FakeFpga fake;
  Fpga fpga(fake);
  fpga.configure_pwm({2500, 50, 4});
  namespace p = reg::pwm;
  namespace e = reg::enc;
  EXPECT_EQ(fake.reg(p::addr(p::kTop)), 2500);
  EXPECT_EQ(fake.reg(p::addr(p::kDeadtime)), 50);
  EXPECT_EQ(fake.reg(p::addr(p::kWatchdog)), 4);
  EXPECT_EQ(fake.reg(p::addr(p::kCtrl)), 0);
  fpga.set_duty(-100);
  EXPECT_EQ(fake.reg(p::addr(p::kDuty)), 0xFF9C);
  fpga.set_pwm_enable(true);
  EXPECT_EQ(fake.reg(p::addr(p::kCtrl)), p::ctrl::kEnable);
  EncoderConfig config;
  fpga.configure_encoder(config);
  EXPECT_EQ(fake.reg(e::addr(e::kCtrl)), e::ctrl::kAdcEn);
  EXPECT_EQ(fake.reg(e::addr(e::kAmpMin)), 12000);
  EXPECT_EQ(fake.reg(e::addr(e::kAmpMax)), 36000);
  EXPECT_EQ(fake.reg(e::addr(e::kSinGain)), 0x4000);
}

TEST(Fpga, ReportsPortCounters) {
  FakeFpga fake;
  Fpga fpga(fake);
  fake.set_checksum_count(0, 0x00012345u);
  EXPECT_EQ(fpga.counters(Port::kFog).checksum, 0x00012345u);
  EXPECT_EQ(fpga.counters(Port::kIncl).checksum, 0u);
}

TEST(Fpga, BusTestAndWatchdog) {
  FakeFpga fake;
  Fpga fpga(fake);
  EXPECT_EQ(fpga.id(), reg::sys::kIdReset);
  EXPECT_TRUE(fpga.scratch_test());
  FakeScenario broken;
  broken.scratch_ok = false;
  FakeFpga bad(broken);
  EXPECT_FALSE(Fpga(bad).scratch_test());
  fpga.configure_watchdog(2);
  EXPECT_EQ(fake.reg(reg::sys::addr(reg::sys::kWdogTimeout)), 2);
  EXPECT_GE(fake.wdog_kicks(), 1u);
  fake.advance_us(5000);
  EXPECT_TRUE(fpga.watchdog_expired());
  fpga.clear_watchdog_expired();
  EXPECT_FALSE(fpga.watchdog_expired());
}

TEST(MmioBus, MapsWordAddressesToTwiceTheByteOffset) {
  std::array<std::uint16_t, 0x400> window{};
  MmioBus bus(reinterpret_cast<std::uintptr_t>(window.data()));
  const std::uint16_t tx_data = reg::tx::addr(reg::tx::kData), enc_status = reg::enc::addr(reg::enc::kStatus);
  bus.write(tx_data, 0x41);
  EXPECT_EQ(window[tx_data], 0x41);
  window[enc_status] = 0xBEEF;
  EXPECT_EQ(bus.read(enc_status), 0xBEEF);
  EXPECT_FALSE(bus.wait_for_interrupt(10));                              // no hook installed
  EXPECT_EQ(MmioBus::byte_address(kEmifCs2Base, tx_data), 0x60000406u);  // word 0x203 at twice its offset
  // The driver works over it like over any Bus.
  window[reg::sys::addr(reg::sys::kId)] = reg::sys::kIdReset;
  EXPECT_EQ(Fpga(bus).id(), reg::sys::kIdReset);
}

}  // namespace
}  // namespace nf::dsp::hal
