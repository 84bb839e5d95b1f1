#pragma once
// Word addresses and fields of rtl/top/regmap.json as the FPGA model decodes them (block base +
// register offset; per-port offsets inside the uart stride). Kept in step with the map by
// tests/sim/fpga_model_test.cpp, which checks every one against the generated
// dsp/hal/registers.hpp once that is available.

#include <cstdint>

namespace nf::sim::fpga_regs {

namespace sys {
inline constexpr std::uint16_t kId = 0x000, kVersion = 0x001, kScratch = 0x002, kTimeLo = 0x003, kTimeHi = 0x004;
inline constexpr std::uint16_t kIrqStatus = 0x005, kIrqEnable = 0x006, kIrqRaw = 0x007;
inline constexpr std::uint16_t kWdogTimeout = 0x008, kWdogKick = 0x009, kWdogStatus = 0x00A;
inline constexpr std::uint16_t kIrqFog = 1u << 0, kIrqIncl = 1u << 1, kIrqCompass = 1u << 2, kIrqGps = 1u << 3;
inline constexpr std::uint16_t kIrqSpare = 1u << 4, kIrqHost = 1u << 5, kIrqPwmPeriod = 1u << 6;
inline constexpr std::uint16_t kIrqFault = 1u << 7, kIrqTxEmpty = 1u << 8;
}  // namespace sys

namespace uart {
inline constexpr std::uint16_t kBase = 0x100, kStride = 0x20;
inline constexpr std::uint16_t kCtrl = 0x00, kBaudLo = 0x01, kBaudHi = 0x02, kSyncLo = 0x03, kSyncHi = 0x04;
inline constexpr std::uint16_t kFrameCfg = 0x05, kChecksumFrom = 0x06, kStatus = 0x07, kCmd = 0x08, kRxData = 0x09;
inline constexpr std::uint16_t kByteTimeLo = 0x0A, kFrameData = 0x0C, kFrameTimeLo = 0x0D, kOverrunCount = 0x0F;
inline constexpr std::uint16_t kCntGoodLo = 0x10, kCntChecksumLo = 0x12, kCntSkippedLo = 0x14, kCntOverrunLo = 0x16;
inline constexpr std::uint16_t kCntLineErrLo = 0x18, kFrameFifoCount = 0x1A, kFrameDropCount = 0x1B;
inline constexpr std::uint16_t kCtrlParityMask = 0x3, kCtrlStop2 = 1u << 2, kCtrlFrameEn = 1u << 3;
enum Port : int { kFog = 0, kIncl = 1, kCompass = 2, kGps = 3, kSpare = 4, kHost = 5 };
constexpr std::uint16_t addr(int port, std::uint16_t reg) { return static_cast<std::uint16_t>(kBase + port * kStride + reg); }
// frame_cfg: sync_len 2:0, frame_len 9:3, checksum 12:10.
constexpr std::uint16_t frame_cfg(unsigned sync_len, unsigned frame_len, unsigned checksum) {
  return static_cast<std::uint16_t>((sync_len & 7u) | (frame_len & 0x7Fu) << 3 | (checksum & 7u) << 10);
}
}  // namespace uart

namespace tx {
inline constexpr std::uint16_t kCtrl = 0x200, kBaudLo = 0x201, kBaudHi = 0x202, kData = 0x203, kStatus = 0x204, kCmd = 0x205;
}  // namespace tx

namespace enc {
inline constexpr std::uint16_t kBase = 0x300;
inline constexpr std::uint16_t kCtrl = 0x00, kCmd = 0x01, kAdcPeriod = 0x02, kSinOffset = 0x03, kCosOffset = 0x04;
inline constexpr std::uint16_t kSinGain = 0x05, kCosGain = 0x06, kQuad = 0x07, kAmpMin = 0x08, kAmpMax = 0x09;
inline constexpr std::uint16_t kPositionLo = 0x0A, kPhase = 0x0C, kMagnitude = 0x0D, kIndexPositionLo = 0x0E;
inline constexpr std::uint16_t kStatus = 0x10, kStatSinMin = 0x11, kStatSinMax = 0x12, kStatCosMin = 0x13;
inline constexpr std::uint16_t kStatCosMax = 0x14, kStatSumMin = 0x15, kStatSumMax = 0x16, kStatDiffMin = 0x17;
inline constexpr std::uint16_t kStatDiffMax = 0x18;
}  // namespace enc

namespace pwm {
inline constexpr std::uint16_t kBase = 0x380;
inline constexpr std::uint16_t kCtrl = 0x00, kCmd = 0x01, kTop = 0x02, kDeadtime = 0x03, kDuty = 0x04;
inline constexpr std::uint16_t kWatchdog = 0x05, kStatus = 0x06, kPeriodCount = 0x07;
}  // namespace pwm

// The baud increment for a line rate: the 16x tick f_clk * inc / 2^24.
constexpr std::uint32_t baud_inc(double baud, double clock_hz = 100e6) {
  return static_cast<std::uint32_t>(baud * 16.0 * 16777216.0 / clock_hz + 0.5);
}

}  // namespace nf::sim::fpga_regs
