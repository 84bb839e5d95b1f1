#pragma once
// Commands from the host on the output port's receive line, NMEA-framed (docs/protocols.md):
//   $PNSKCMD,SEEK,2POS[,<dwell s>]*hh         two-position mode (coarse step, the +-10 deg rule)
//   $PNSKCMD,SEEK,4POS[,<dwell s>]*hh         four-position mode
//   $PNSKCMD,SEEK,NPOS,<n>[,<dwell s>]*hh     n positions (3..36) equally spaced
//   $PNSKCMD,POS,<lat deg>,<N|S>,<lon deg>,<E|W>*hh   site position when no GPS
//   $PNSKCMD,ABORT*hh                         stop seeking, release the turntable
//   $PNSKCMD,STATUS*hh                        report state and counters now
//   $PNSKCMD,TALKER,<XX>*hh                   the heading sentence's talker from now on ($XXHDT):
//                                             two upper-case letters, not P... (is_heading_talker)
//   $PNSKCAL,<id>,<index offset deg>,<scale factor ppm>[,<offset sigma arcsec>,<scale sigma ppm>]*hh
//                                             the unit's installation calibration (docs/calibration.md)

#include <optional>
#include <string>
#include <string_view>

#include "dsp/common/expected.hpp"

namespace nf::dsp::protocol {

enum class HostCommandKind { Seek, Position, Abort, Status, Talker, Calibration };
enum class SeekMode { TwoPosition, FourPosition, NPosition };

struct HostCommand {
  HostCommandKind kind = HostCommandKind::Status;
  SeekMode mode = SeekMode::TwoPosition;  // Seek
  int positions = 2;                      // Seek: 2, 4 or n
  std::optional<double> dwell_s;          // Seek: absent = the configured default
  double latitude_rad = 0.0;              // Position
  double longitude_rad = 0.0;             // Position
  std::string talker;                     // Talker: two letters, is_heading_talker()
  std::string calibration_id;             // Calibration: 1..16 of [A-Za-z0-9._-]
  double index_offset_rad = 0.0;          // Calibration: [0, 2 pi)
  double scale_factor_ppm = 0.0;          // Calibration: within +-5000 ppm
  double sigma_index_offset_rad = 0.0;    // Calibration: the 1-sigma, when given (0 otherwise)
  double sigma_scale_factor_ppm = 0.0;
};

inline constexpr double kMinDwellS = 1.0;  // short dwells prove the chain at rtl fidelity
inline constexpr double kMaxDwellS = 3600.0;

// Refuses what split_nmea refuses, another address ("address"), an unknown verb ("command"), and
// missing, extra or out-of-range arguments, named by the argument ("SEEK.dwell_s", "POS.latitude",
// "TALKER.talker", "PNSKCAL.scale_factor_ppm").
Expected<HostCommand> parse_host_command(std::string_view line);

}  // namespace nf::dsp::protocol
