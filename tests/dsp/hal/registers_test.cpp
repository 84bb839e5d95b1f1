// The generated dsp/hal/registers.hpp against rtl/top/regmap.json: the naming pattern firmware and
// models are written against, and a handful of values read off the json by hand.
#include "dsp/hal/registers.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <type_traits>

namespace reg = nf::dsp::hal::reg;

// Compile-time: a renamed or moved register breaks the build, not only this test.
static_assert(reg::uart::addr(reg::uart::Port::kIncl, reg::uart::kFrameData) == 0x12C);
static_assert(reg::uart::ctrl::kFrameEn == 0x8);
static_assert(reg::sys::kTimeHi == 0x04);
static_assert(reg::enc::kSinGainReset == 0x4000);
static_assert(std::is_same_v<decltype(reg::uart::kBaudReset), const std::uint32_t>);

TEST(Registers, BlockBasesAndUartInstances) {
  EXPECT_EQ(reg::sys::kBase, 0x000);
  EXPECT_EQ(reg::uart::kBase, 0x100);
  EXPECT_EQ(reg::uart::kStride, 0x20);
  EXPECT_EQ(reg::uart::kCount, 6);
  EXPECT_EQ(reg::tx::kBase, 0x200);
  EXPECT_EQ(reg::enc::kBase, 0x300);
  EXPECT_EQ(reg::pwm::kBase, 0x380);
  EXPECT_EQ(static_cast<int>(reg::uart::Port::kHost), 5);
  EXPECT_EQ(reg::uart::addr(reg::uart::Port::kFog, reg::uart::kCtrl), 0x100);
  EXPECT_EQ(reg::uart::addr(reg::uart::Port::kHost, reg::uart::kFrameDropCount), 0x1BB);
  EXPECT_EQ(reg::pwm::addr(reg::pwm::kDuty), 0x384);
  EXPECT_EQ(reg::sys::addr(reg::sys::kId), 0x000);
}

TEST(Registers, WideRegistersAreTwoWords) {
  EXPECT_EQ(reg::sys::kTimeLo, 0x03);
  EXPECT_EQ(reg::uart::kBaudLo, 0x01);
  EXPECT_EQ(reg::uart::kBaudHi, 0x02);
  EXPECT_EQ(reg::uart::kCntLineErrHi, 0x19);
  EXPECT_EQ(reg::enc::kIndexPositionLo, 0x0E);
  EXPECT_EQ(reg::enc::kIndexPositionHi, 0x0F);
}

TEST(Registers, ResetValues) {
  EXPECT_EQ(reg::sys::kIdReset, 0x4E53);
  EXPECT_EQ(reg::sys::kVersionReset, 0x0100);
  EXPECT_EQ(reg::enc::kAdcPeriodReset, 5000);
  EXPECT_EQ(reg::pwm::kTopReset, 2500);
  EXPECT_EQ(reg::pwm::kDeadtimeReset, 50);
  EXPECT_EQ(reg::uart::kBaudReset, 0u);
}

TEST(Registers, FieldShiftsMasksAndBits) {
  EXPECT_EQ(reg::uart::ctrl::kParityShift, 0u);
  EXPECT_EQ(reg::uart::ctrl::kParityMask, 0x0003);
  EXPECT_EQ(reg::uart::frame_cfg::kFrameLenShift, 3u);
  EXPECT_EQ(reg::uart::frame_cfg::kFrameLenMask, 0x03F8);
  EXPECT_EQ(reg::uart::frame_cfg::kChecksumMask, 0x1C00);
  EXPECT_EQ(reg::uart::rx_data::kValid, 0x8000);
  EXPECT_EQ(reg::uart::rx_data::kFlagsMask, 0x0F00);
  EXPECT_EQ(reg::sys::irq_status::kTxEmpty, 0x0100);
  EXPECT_EQ(reg::sys::irq_status::kPwmPeriodShift, 6u);
  EXPECT_EQ(reg::enc::status::kSampleCountMask, 0xFF00);
  EXPECT_EQ(reg::sys::wdog_status::kExpired, 0x0001);
  // A field value placed with its shift lands inside its mask.
  const auto frame_len = static_cast<std::uint16_t>(20u << reg::uart::frame_cfg::kFrameLenShift);
  EXPECT_EQ(frame_len & ~reg::uart::frame_cfg::kFrameLenMask, 0);
}
