#pragma once
// What an installation calibration may hold (docs/calibration.md): its name, as the firmware reports
// it in $PNSKPRG, and the scale-factor range. One place for the $PNSKCAL parser
// (dsp/protocol/host_command) and the calibration's estimate and files (dsp/northfinding, apps).

#include <cstddef>
#include <string_view>

namespace nf::dsp {

inline constexpr std::size_t kMaxCalibrationIdLength = 16;
inline constexpr double kMaxScaleFactorPpm = 5000.0;

// An index offset in degrees as files and sentences give it: 0 <= offset < 360.
inline bool valid_index_offset_deg(double deg) { return deg >= 0.0 && deg < 360.0; }
inline bool valid_scale_factor_ppm(double ppm) { return ppm >= -kMaxScaleFactorPpm && ppm <= kMaxScaleFactorPpm; }

// 1..16 of [A-Za-z0-9._-]: safe in a sentence field and a file name.
inline bool valid_calibration_id(std::string_view id) {
  if (id.empty() || id.size() > kMaxCalibrationIdLength) return false;
  for (char c : id)
    if (!((c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '.' || c == '_' ||
          c == '-'))
      return false;
  return true;
}

}  // namespace nf::dsp
