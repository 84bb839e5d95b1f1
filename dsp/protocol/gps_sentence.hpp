#pragma once
// Position from the GPS: NMEA 0183 GGA and RMC from any talker (GP, GN, GL, GA, GB, BD, GQ, GI,
// ...), as real receivers send them (docs/protocols.md "GPS"): up to kNmeaMaxLength characters,
// extra trailing fields, NMEA 2.3 and 4.x RMC (mode indicator, navigational status), any number of
// decimals, empty fields.

#include <optional>
#include <string_view>

#include "dsp/common/expected.hpp"

namespace nf::dsp::protocol {

struct GpsFix {
  bool valid = false;                   // a usable fix (fix_quality_usable(quality)) with a latitude and a longitude
  std::optional<double> latitude_rad;   // north positive; absent when the receiver sends none
  std::optional<double> longitude_rad;  // east positive
  std::optional<double> utc_s;          // seconds since midnight UTC
  // GGA: the fix quality field (0..9; an empty field is 0). RMC: the same code for its status and
  // mode indicator: status V 0; status A with mode A 1, D 2, P 3, R 4, F 5, E 6, M 7, S 8, N 0, or
  // 1 when the sentence has no mode indicator (NMEA before 2.3).
  int quality = 0;
  std::optional<char> mode;                 // RMC NMEA 2.3+ mode indicator (A D E F M N P R S)
  std::optional<char> navigational_status;  // RMC NMEA 4.1+ (S safe, C caution, U unsafe, V not given)
  std::optional<int> satellites;            // GGA only
  std::optional<double> hdop;               // GGA only
  std::optional<double> altitude_m;         // GGA only, above mean sea level
};

// Whether a fix of this quality gives a latitude the instrument may use (north finding needs about
// 0.1 deg): 1 GPS, 2 DGPS, 3 PPS, 4 RTK fixed, 5 RTK float, 6 estimated (dead reckoning), 7 manual
// input, 9 SBAS yes; 0 no fix and 8 simulator no. docs/protocols.md gives the reasons.
bool fix_quality_usable(int quality);

// One GGA or RMC line. Refuses what split_nmea refuses, another sentence type ("address"), too few
// fields ("GGA.fields": at least 12, through the geoid separation's unit; "RMC.fields": at least 9,
// through the date; gpsd 3.22 reads no fewer), and malformed or out-of-range fields, named as
// "GGA.latitude", "RMC.status", "RMC.mode" and so on with what was expected. Fields after the
// last one the standard defines are ignored. A sentence without a fix (empty position fields, or
// a quality or mode that is no fix) decodes with valid false.
Expected<GpsFix> decode_gps_sentence(std::string_view line);

}  // namespace nf::dsp::protocol
