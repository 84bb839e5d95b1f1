#pragma once
// TEMPORARY stand-in for the generated dsp/hal/registers.hpp (branch regmap, built from
// rtl/top/regmap.json), written by hand from that file with the naming the regmap helper announced,
// so that the driver compiles before the generator lands on main. Deleted when it does.
// Multi-bit fields: kXxxMask is the mask in place, kXxxShift its lowest bit.

#include <cstdint>

namespace nf::dsp::hal::reg {

namespace sys {
inline constexpr std::uint16_t kId = 0x000, kVersion = 0x001, kScratch = 0x002, kTimeLo = 0x003, kTimeHi = 0x004,
                               kIrqStatus = 0x005, kIrqEnable = 0x006, kIrqRaw = 0x007, kWdogTimeout = 0x008,
                               kWdogKick = 0x009, kWdogStatus = 0x00A;
namespace id {
inline constexpr std::uint16_t kReset = 0x4E53;
}
namespace irq_status {
inline constexpr std::uint16_t kFog = 1u << 0, kIncl = 1u << 1, kCompass = 1u << 2, kGps = 1u << 3, kSpare = 1u << 4,
                               kHost = 1u << 5, kPwmPeriod = 1u << 6, kFault = 1u << 7, kTxEmpty = 1u << 8;
}
namespace wdog_status {
inline constexpr std::uint16_t kExpired = 1u << 0;
}
}  // namespace sys

namespace uart {
enum class Port : std::uint16_t { kFog = 0, kIncl, kCompass, kGps, kSpare, kHost };
inline constexpr std::uint16_t kBase = 0x100, kStride = 0x20, kCount = 6;
inline constexpr std::uint16_t kCtrl = 0x00, kBaudLo = 0x01, kBaudHi = 0x02, kSyncLo = 0x03, kSyncHi = 0x04,
                               kFrameCfg = 0x05, kChecksumFrom = 0x06, kStatus = 0x07, kCmd = 0x08, kRxData = 0x09,
                               kByteTimeLo = 0x0A, kByteTimeHi = 0x0B, kFrameData = 0x0C, kFrameTimeLo = 0x0D,
                               kFrameTimeHi = 0x0E, kOverrunCount = 0x0F, kCntGoodLo = 0x10, kCntGoodHi = 0x11,
                               kCntChecksumLo = 0x12, kCntChecksumHi = 0x13, kCntSkippedLo = 0x14,
                               kCntSkippedHi = 0x15, kCntOverrunLo = 0x16, kCntOverrunHi = 0x17,
                               kCntLineErrLo = 0x18, kCntLineErrHi = 0x19, kFrameFifoCount = 0x1A,
                               kFrameDropCount = 0x1B;
constexpr std::uint16_t addr(Port p, std::uint16_t offset) {
  return static_cast<std::uint16_t>(kBase + kStride * static_cast<std::uint16_t>(p) + offset);
}
namespace ctrl {
inline constexpr std::uint16_t kParityMask = 0x3, kParityShift = 0, kStop2 = 1u << 2, kFrameEn = 1u << 3;
}
namespace frame_cfg {
inline constexpr std::uint16_t kSyncLenMask = 0x7, kSyncLenShift = 0, kFrameLenMask = 0x7Fu << 3,
                               kFrameLenShift = 3, kChecksumMask = 0x7u << 10, kChecksumShift = 10;
}
namespace status {
inline constexpr std::uint16_t kFifoCountMask = 0x3F, kFifoCountShift = 0, kOverrun = 1u << 8, kByteValid = 1u << 9,
                               kFrameValid = 1u << 10, kFrameOverflow = 1u << 11;
}
namespace cmd {
inline constexpr std::uint16_t kClearOverrun = 1u << 0, kClearFrameOverflow = 1u << 1;
}
namespace rx_data {
inline constexpr std::uint16_t kDataMask = 0xFF, kDataShift = 0, kFlagsMask = 0xFu << 8, kFlagsShift = 8,
                               kGap = 1u << 12, kValid = 1u << 15;
}
namespace frame_data {
inline constexpr std::uint16_t kDataMask = 0xFF, kDataShift = 0, kFirst = 1u << 8, kLast = 1u << 9, kValid = 1u << 15;
}
}  // namespace uart

namespace tx {
inline constexpr std::uint16_t kCtrl = 0x200, kBaudLo = 0x201, kBaudHi = 0x202, kData = 0x203, kStatus = 0x204,
                               kCmd = 0x205;
namespace status {
inline constexpr std::uint16_t kFreeMask = 0xFF, kFreeShift = 0, kBusy = 1u << 8, kEmpty = 1u << 9,
                               kDropped = 1u << 10;
}
namespace cmd {
inline constexpr std::uint16_t kClearDropped = 1u << 0;
}
}  // namespace tx

namespace enc {
inline constexpr std::uint16_t kCtrl = 0x300, kCmd = 0x301, kAdcPeriod = 0x302, kSinOffset = 0x303,
                               kCosOffset = 0x304, kSinGain = 0x305, kCosGain = 0x306, kQuad = 0x307,
                               kAmpMin = 0x308, kAmpMax = 0x309, kPositionLo = 0x30A, kPositionHi = 0x30B,
                               kPhase = 0x30C, kMagnitude = 0x30D, kIndexPositionLo = 0x30E,
                               kIndexPositionHi = 0x30F, kStatus = 0x310;
namespace ctrl {
inline constexpr std::uint16_t kAdcEn = 1u << 0;
}
namespace cmd {
inline constexpr std::uint16_t kClear = 1u << 0, kStatClear = 1u << 1, kFaultClear = 1u << 2;
}
namespace status {
inline constexpr std::uint16_t kIndexSeen = 1u << 0, kFaultAmplitude = 1u << 1, kFaultOverspeed = 1u << 2,
                               kAmplitudeNow = 1u << 3, kSampleCountMask = 0xFFu << 8, kSampleCountShift = 8;
}
}  // namespace enc

namespace pwm {
inline constexpr std::uint16_t kCtrl = 0x380, kCmd = 0x381, kTop = 0x382, kDeadtime = 0x383, kDuty = 0x384,
                               kWatchdog = 0x385, kStatus = 0x386, kPeriodCount = 0x387;
namespace ctrl {
inline constexpr std::uint16_t kEnable = 1u << 0;
}
namespace cmd {
inline constexpr std::uint16_t kFaultClear = 1u << 0;
}
namespace status {
inline constexpr std::uint16_t kFaultLatched = 1u << 0, kWatchdog = 1u << 1;
}
}  // namespace pwm

}  // namespace nf::dsp::hal::reg
