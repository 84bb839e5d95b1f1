#include "dsp/protocol/gps_sentence.hpp"

#include <cmath>
#include <string>

#include "dsp/math/units.hpp"
#include "dsp/protocol/nmea.hpp"
#include "dsp/protocol/text.hpp"

namespace nf::dsp::protocol {
namespace {

Error bad(const std::string& type, const char* field, std::string_view value, const char* expected) {
  return make_error(type + "." + field, "'" + printable(value) + "': expected " + expected);
}

// hhmmss[.ss] -> seconds since midnight.
Expected<std::optional<double>> parse_time(const std::string& type, std::string_view f) {
  if (f.empty()) return std::optional<double>();
  const std::optional<double> v = parse_decimal(f);
  if (!v || *v < 0.0 || f.size() < 6) return bad(type, "time", f, "hhmmss.ss");
  const double hh = std::floor(*v / 10000.0), mm = std::floor((*v - hh * 10000.0) / 100.0),
               ss = *v - hh * 10000.0 - mm * 100.0;
  if (hh > 23.0 || mm > 59.0 || ss >= 61.0) return bad(type, "time", f, "hhmmss.ss with hh < 24, mm < 60, ss < 61");
  return std::optional<double>(hh * 3600.0 + mm * 60.0 + ss);
}

// (d)ddmm.mmmm plus hemisphere -> radians; both empty -> none.
Expected<std::optional<double>> parse_angle(const std::string& type, const char* field, std::string_view value,
                                            std::string_view hemi, char positive, char negative, double max_deg) {
  if (value.empty() && hemi.empty()) return std::optional<double>();
  const std::optional<double> v = parse_decimal(value);
  if (!v || *v < 0.0) return bad(type, field, value, max_deg > 90.0 ? "dddmm.mmmm" : "ddmm.mmmm");
  const double deg = std::floor(*v / 100.0), minutes = *v - deg * 100.0;
  if (minutes >= 60.0 || deg + minutes / 60.0 > max_deg)
    return bad(type, field, value, max_deg > 90.0 ? "dddmm.mmmm up to 180 deg" : "ddmm.mmmm up to 90 deg");
  if (hemi.size() != 1 || (hemi[0] != positive && hemi[0] != negative)) {
    const std::string expected = std::string("'") + positive + "' or '" + negative + "'";
    return bad(type, (std::string(field) + "_hemisphere").c_str(), hemi, expected.c_str());
  }
  const double signed_deg = (hemi[0] == positive ? 1.0 : -1.0) * (deg + minutes / 60.0);
  return std::optional<double>(deg_to_rad(signed_deg));
}

// A one-letter field from `allowed`; empty -> none.
Expected<std::optional<char>> parse_letter(const std::string& type, const char* field, std::string_view value,
                                           std::string_view allowed, const char* expected) {
  if (value.empty()) return std::optional<char>();
  if (value.size() != 1 || allowed.find(value[0]) == std::string_view::npos) return bad(type, field, value, expected);
  return std::optional<char>(value[0]);
}

// The GGA fix quality code of an RMC mode indicator (NMEA 2.3+, the FAA mode).
int quality_of_mode(char mode) {
  switch (mode) {
    case 'A': return 1;  // autonomous
    case 'D': return 2;  // differential
    case 'P': return 3;  // precise
    case 'R': return 4;  // RTK fixed
    case 'F': return 5;  // RTK float
    case 'E': return 6;  // estimated (dead reckoning)
    case 'M': return 7;  // manual input
    case 'S': return 8;  // simulator
    default: return 0;   // 'N' not valid
  }
}

Expected<GpsFix> decode_gga(const NmeaSentence& s) {
  const std::string t = "GGA";
  // time, lat, N/S, lon, E/W, quality, satellites, hdop, altitude, M, geoid separation, M
  // [, DGPS age, station id]; what follows the station id is a receiver's own.
  if (s.fields.size() < 12)
    return make_error("GGA.fields", std::to_string(s.fields.size()) +
                                        " fields, expected at least 12 (through the geoid separation's unit)");
  GpsFix fix;
  auto time = parse_time(t, s.fields[0]);
  if (!time) return time.error();
  fix.utc_s = *time;
  auto lat = parse_angle(t, "latitude", s.fields[1], s.fields[2], 'N', 'S', 90.0);
  if (!lat) return lat.error();
  auto lon = parse_angle(t, "longitude", s.fields[3], s.fields[4], 'E', 'W', 180.0);
  if (!lon) return lon.error();
  fix.latitude_rad = *lat;
  fix.longitude_rad = *lon;
  if (!s.fields[5].empty()) {  // empty: no fix (a receiver that has none yet)
    const std::optional<long> q = parse_count(s.fields[5]);
    if (!q || *q > 9) return bad(t, "quality", s.fields[5], "a fix quality 0..9");
    fix.quality = static_cast<int>(*q);
  }
  if (!s.fields[6].empty()) {
    const std::optional<long> n = parse_count(s.fields[6]);
    if (!n || *n > 99) return bad(t, "satellites", s.fields[6], "a count 0..99");
    fix.satellites = static_cast<int>(*n);
  }
  if (!s.fields[7].empty()) {
    const std::optional<double> h = parse_decimal(s.fields[7]);
    if (!h || *h < 0.0) return bad(t, "hdop", s.fields[7], "a dilution >= 0");
    fix.hdop = *h;
  }
  if (!s.fields[8].empty()) {
    const std::optional<double> a = parse_decimal(s.fields[8]);
    if (!a) return bad(t, "altitude", s.fields[8], "metres");
    if (s.fields[9] != "M") return bad(t, "altitude_unit", s.fields[9], "'M'");
    fix.altitude_m = *a;
  }
  fix.valid = fix_quality_usable(fix.quality) && fix.latitude_rad && fix.longitude_rad;
  return fix;
}

Expected<GpsFix> decode_rmc(const NmeaSentence& s) {
  const std::string t = "RMC";
  // time, status, lat, N/S, lon, E/W, speed, course, date [, magnetic variation, E/W
  // [, mode (2.3) [, navigational status (4.1)]]]; what follows is a receiver's own.
  if (s.fields.size() < 9)
    return make_error("RMC.fields",
                      std::to_string(s.fields.size()) + " fields, expected at least 9 (through the date)");
  GpsFix fix;
  auto time = parse_time(t, s.fields[0]);
  if (!time) return time.error();
  fix.utc_s = *time;
  if (s.fields[1] != "A" && s.fields[1] != "V") return bad(t, "status", s.fields[1], "'A' (valid) or 'V' (void)");
  auto lat = parse_angle(t, "latitude", s.fields[2], s.fields[3], 'N', 'S', 90.0);
  if (!lat) return lat.error();
  auto lon = parse_angle(t, "longitude", s.fields[4], s.fields[5], 'E', 'W', 180.0);
  if (!lon) return lon.error();
  fix.latitude_rad = *lat;
  fix.longitude_rad = *lon;
  if (s.fields.size() > 11) {
    auto mode = parse_letter(t, "mode", s.fields[11], "ADEFMNPRS", "a mode indicator A, D, E, F, M, N, P, R or S");
    if (!mode) return mode.error();
    fix.mode = *mode;
  }
  if (s.fields.size() > 12) {
    auto nav = parse_letter(t, "navigational_status", s.fields[12], "SCUV", "a navigational status S, C, U or V");
    if (!nav) return nav.error();
    fix.navigational_status = *nav;
  }
  if (s.fields[1] == "A") fix.quality = fix.mode ? quality_of_mode(*fix.mode) : 1;
  fix.valid = fix_quality_usable(fix.quality) && fix.latitude_rad && fix.longitude_rad;
  return fix;
}

}  // namespace

bool fix_quality_usable(int quality) { return quality >= 1 && quality <= 9 && quality != 8; }

Expected<GpsFix> decode_gps_sentence(std::string_view line) {
  const Expected<NmeaSentence> s = split_nmea(line);
  if (!s) return s.error();
  if (s->address.size() == 5 && s->address.substr(2) == "GGA") return decode_gga(*s);
  if (s->address.size() == 5 && s->address.substr(2) == "RMC") return decode_rmc(*s);
  return make_error("address", "'" + std::string(s->address) + "' is neither a GGA nor an RMC sentence");
}

}  // namespace nf::dsp::protocol
