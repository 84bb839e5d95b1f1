#pragma once
// Word addresses and fields of the register map as the FPGA model decodes them: every value comes
// from the generated dsp/hal/registers.hpp (rtl/top/regmap.json, the one source), renamed into
// the absolute addresses and short names the model's decoder switches on.

#include <cstdint>

#include "dsp/hal/registers.hpp"

namespace nf::sim::fpga_regs {

namespace g = nf::dsp::hal::reg;

namespace sys {
inline constexpr std::uint16_t kId = g::sys::addr(g::sys::kId), kVersion = g::sys::addr(g::sys::kVersion);
inline constexpr std::uint16_t kScratch = g::sys::addr(g::sys::kScratch);
inline constexpr std::uint16_t kTimeLo = g::sys::addr(g::sys::kTimeLo), kTimeHi = g::sys::addr(g::sys::kTimeHi);
inline constexpr std::uint16_t kIrqStatus = g::sys::addr(g::sys::kIrqStatus),
                               kIrqEnable = g::sys::addr(g::sys::kIrqEnable);
inline constexpr std::uint16_t kIrqRaw = g::sys::addr(g::sys::kIrqRaw),
                               kWdogTimeout = g::sys::addr(g::sys::kWdogTimeout);
inline constexpr std::uint16_t kWdogKick = g::sys::addr(g::sys::kWdogKick),
                               kWdogStatus = g::sys::addr(g::sys::kWdogStatus);
namespace b = g::sys::irq_status;
inline constexpr std::uint16_t kIrqFog = b::kFog, kIrqIncl = b::kIncl, kIrqCompass = b::kCompass, kIrqGps = b::kGps;
inline constexpr std::uint16_t kIrqSpare = b::kSpare, kIrqHost = b::kHost, kIrqPwmPeriod = b::kPwmPeriod;
inline constexpr std::uint16_t kIrqFault = b::kFault, kIrqTxEmpty = b::kTxEmpty;
}  // namespace sys

namespace uart {
namespace u = g::uart;
inline constexpr std::uint16_t kBase = u::kBase, kStride = u::kStride;
inline constexpr std::uint16_t kCtrl = u::kCtrl, kBaudLo = u::kBaudLo, kBaudHi = u::kBaudHi, kSyncLo = u::kSyncLo;
inline constexpr std::uint16_t kSyncHi = u::kSyncHi, kFrameCfg = u::kFrameCfg, kChecksumFrom = u::kChecksumFrom;
inline constexpr std::uint16_t kStatus = u::kStatus, kCmd = u::kCmd, kRxData = u::kRxData, kByteTimeLo = u::kByteTimeLo;
inline constexpr std::uint16_t kFrameData = u::kFrameData, kFrameTimeLo = u::kFrameTimeLo,
                               kOverrunCount = u::kOverrunCount;
inline constexpr std::uint16_t kCntGoodLo = u::kCntGoodLo, kCntChecksumLo = u::kCntChecksumLo;
inline constexpr std::uint16_t kCntSkippedLo = u::kCntSkippedLo, kCntOverrunLo = u::kCntOverrunLo;
inline constexpr std::uint16_t kCntLineErrLo = u::kCntLineErrLo, kFrameFifoCount = u::kFrameFifoCount;
inline constexpr std::uint16_t kFrameDropCount = u::kFrameDropCount;
inline constexpr std::uint16_t kCtrlParityMask = u::ctrl::kParityMask, kCtrlStop2 = u::ctrl::kStop2;
inline constexpr std::uint16_t kCtrlFrameEn = u::ctrl::kFrameEn;
enum Port : int { kFog = 0, kIncl = 1, kCompass = 2, kGps = 3, kSpare = 4, kHost = 5 };
constexpr std::uint16_t addr(int port, std::uint16_t reg) {
  return g::uart::addr(static_cast<g::uart::Port>(port), reg);
}
constexpr std::uint16_t frame_cfg(unsigned sync_len, unsigned frame_len, unsigned checksum) {
  namespace f = u::frame_cfg;
  return static_cast<std::uint16_t>((sync_len << f::kSyncLenShift & f::kSyncLenMask) |
                                    (frame_len << f::kFrameLenShift & f::kFrameLenMask) |
                                    (checksum << f::kChecksumShift & f::kChecksumMask));
}
}  // namespace uart

namespace tx {
inline constexpr std::uint16_t kCtrl = g::tx::kBase + g::tx::kCtrl, kBaudLo = g::tx::kBase + g::tx::kBaudLo;
inline constexpr std::uint16_t kBaudHi = g::tx::kBase + g::tx::kBaudHi, kData = g::tx::kBase + g::tx::kData;
inline constexpr std::uint16_t kStatus = g::tx::kBase + g::tx::kStatus, kCmd = g::tx::kBase + g::tx::kCmd;
}  // namespace tx

namespace enc {
namespace e = g::enc;
inline constexpr std::uint16_t kBase = e::kBase;
inline constexpr std::uint16_t kCtrl = e::kCtrl, kCmd = e::kCmd, kAdcPeriod = e::kAdcPeriod, kSinOffset = e::kSinOffset;
inline constexpr std::uint16_t kCosOffset = e::kCosOffset, kSinGain = e::kSinGain, kCosGain = e::kCosGain,
                               kQuad = e::kQuad;
inline constexpr std::uint16_t kAmpMin = e::kAmpMin, kAmpMax = e::kAmpMax, kPositionLo = e::kPositionLo;
inline constexpr std::uint16_t kPhase = e::kPhase, kMagnitude = e::kMagnitude, kIndexPositionLo = e::kIndexPositionLo;
inline constexpr std::uint16_t kStatus = e::kStatus, kStatSinMin = e::kStatSinMin, kStatSinMax = e::kStatSinMax;
inline constexpr std::uint16_t kStatCosMin = e::kStatCosMin, kStatCosMax = e::kStatCosMax, kStatSumMin = e::kStatSumMin;
inline constexpr std::uint16_t kStatSumMax = e::kStatSumMax, kStatDiffMin = e::kStatDiffMin,
                               kStatDiffMax = e::kStatDiffMax;
}  // namespace enc

namespace pwm {
namespace p = g::pwm;
inline constexpr std::uint16_t kBase = p::kBase;
inline constexpr std::uint16_t kCtrl = p::kCtrl, kCmd = p::kCmd, kTop = p::kTop, kDeadtime = p::kDeadtime,
                               kDuty = p::kDuty;
inline constexpr std::uint16_t kWatchdog = p::kWatchdog, kStatus = p::kStatus, kPeriodCount = p::kPeriodCount;
}  // namespace pwm

// The model decodes the blocks by address range: they must lie in this order.
static_assert(tx::kCtrl > uart::kBase + 5 * uart::kStride && enc::kBase > tx::kCmd && pwm::kBase > enc::kStatDiffMax);

// The baud increment for a line rate: the 16x tick f_clk * inc / 2^24.
constexpr std::uint32_t baud_inc(double baud, double clock_hz = 100e6) {
  return static_cast<std::uint32_t>(baud * 16.0 * 16777216.0 / clock_hz + 0.5);
}

}  // namespace nf::sim::fpga_regs
