#pragma once
// Position from the GPS: NMEA 0183 GGA and RMC from any talker (GP, GN, GL, GA, ...).

#include <optional>
#include <string_view>

#include "dsp/common/expected.hpp"

namespace nf::dsp::protocol {

struct GpsFix {
  bool valid = false;                   // GGA quality > 0, or RMC status A
  std::optional<double> latitude_rad;   // north positive; absent when the receiver sends none
  std::optional<double> longitude_rad;  // east positive
  std::optional<double> utc_s;          // seconds since midnight UTC
  int quality = 0;                      // GGA fix quality (0 none, 1 GPS, 2 DGPS, 4 RTK, ...); RMC: 1 if A
  std::optional<int> satellites;        // GGA only
  std::optional<double> hdop;           // GGA only
  std::optional<double> altitude_m;     // GGA only, above mean sea level
};

// One GGA or RMC line. Refuses what split_nmea refuses, another sentence type ("address"), a
// wrong field count ("fields"), and malformed or out-of-range fields, named as "GGA.latitude",
// "RMC.status" and so on. A sentence without a fix (empty position fields) decodes with valid false.
Expected<GpsFix> decode_gps_sentence(std::string_view line);

}  // namespace nf::dsp::protocol
