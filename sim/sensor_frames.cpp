#include "sim/sensor_frames.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "dsp/math/units.hpp"

namespace nf::sim {
namespace {

std::int64_t round_saturate(double v, std::int64_t lo, std::int64_t hi) {
  if (!(v == v)) return 0;
  return std::clamp<std::int64_t>(static_cast<std::int64_t>(std::llround(std::clamp(v, -9e18, 9e18))), lo, hi);
}

void put_le(std::uint8_t* p, std::uint32_t v, int bytes) {
  for (int i = 0; i < bytes; ++i) p[i] = static_cast<std::uint8_t>(v >> (8 * i));
}
void put_be(std::uint8_t* p, std::uint32_t v, int bytes) {
  for (int i = 0; i < bytes; ++i) p[i] = static_cast<std::uint8_t>(v >> (8 * (bytes - 1 - i)));
}

template <std::size_t N>
void seal(std::array<std::uint8_t, N>& f, const ref::FrameProfile& p) {
  static_assert(N <= ref::kMaxFrameLen);
  seal_frame(f.data(), p);
}

std::uint32_t temp16(double c) {
  return static_cast<std::uint32_t>(round_saturate(c * 100.0, -32768, 32767)) & 0xFFFFu;
}

// ddmm.mmmm / dddmm.mmmm with hemisphere, `decimals` decimals of minutes.
std::string nmea_angle(double rad, int degree_digits, char positive, char negative, int decimals) {
  const double deg = std::abs(dsp::rad_to_deg(rad));
  const double scale = std::pow(10.0, decimals);
  const std::int64_t units_per_degree = std::llround(60.0 * scale);
  const std::int64_t units = std::llround(deg * 60.0 * scale);  // of the last decimal of a minute
  const std::int64_t d = units / units_per_degree;
  const double minutes = static_cast<double>(units - d * units_per_degree) / scale;
  char buf[48];
  std::snprintf(buf, sizeof buf, "%0*lld%0*.*f,%c", degree_digits, static_cast<long long>(d), decimals + 3, decimals,
                minutes, rad < 0 ? negative : positive);
  return buf;
}

std::string fixed(double v, int decimals) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

// The RMC mode indicator (NMEA 2.3) of a GGA fix quality.
char rmc_mode(int quality) {
  switch (quality) {
    case 0: return 'N';
    case 2: return 'D';
    case 3: return 'P';
    case 4: return 'R';
    case 5: return 'F';
    case 6: return 'E';
    case 7: return 'M';
    case 8: return 'S';
    default: return 'A';
  }
}

std::string nmea_time(double utc_s) {
  const long cs = std::lround(std::fmod(std::max(utc_s, 0.0), 86400.0) * 100.0) % 8640000L;
  char buf[16];
  std::snprintf(buf, sizeof buf, "%02ld%02ld%02ld.%02ld", cs / 360000, (cs / 6000) % 60, (cs / 100) % 60, cs % 100);
  return buf;
}

std::string finish(const std::string& body) {
  std::uint8_t x = 0;
  for (char c : body) x = static_cast<std::uint8_t>(x ^ static_cast<std::uint8_t>(c));
  char buf[8];
  std::snprintf(buf, sizeof buf, "*%02X\r\n", x);
  return "$" + body + buf;
}

}  // namespace

void seal_frame(std::uint8_t* frame, const ref::FrameProfile& p) {
  std::copy(p.sync.begin(), p.sync.begin() + p.sync_len, frame);
  const std::size_t at = p.frame_len - ref::checksum_size(p.checksum);
  ref::write_checksum(p.checksum, ref::checksum_of(p.checksum, frame + p.checksum_from, at - p.checksum_from),
                      frame + at);
}

std::array<std::uint8_t, ref::kFogProfile.frame_len> encode_fog_frame(const FogFrameValues& v) {
  std::array<std::uint8_t, ref::kFogProfile.frame_len> f{};
  const auto raw = round_saturate(dsp::rad_to_deg(v.rate_radps) * 1e6, INT32_MIN, INT32_MAX);
  put_le(&f[2], static_cast<std::uint32_t>(raw), 4);
  put_le(&f[6], temp16(v.t1_c), 2);
  put_le(&f[8], temp16(v.t2_c), 2);
  put_le(&f[10], temp16(v.t_circuit_c), 2);
  f[12] = v.status;
  put_le(&f[13], v.aux, 4);
  f[17] = v.counter;
  seal(f, ref::kFogProfile);
  return f;
}

std::array<std::uint8_t, ref::kInclinometerProfile.frame_len> encode_inclinometer_frame(
    const InclinometerFrameValues& v) {
  std::array<std::uint8_t, ref::kInclinometerProfile.frame_len> f{};
  auto raw = [](double rad) {
    return static_cast<std::uint32_t>(round_saturate(dsp::rad_to_deg(rad) / 1e-5 + 3000000.0, 0, 0xFFFFFF));
  };
  put_be(&f[2], raw(v.pitch_rad), 3);
  put_be(&f[5], raw(v.roll_rad), 3);
  put_be(&f[8], temp16(v.temperature_c), 2);
  f[10] = v.status;
  seal(f, ref::kInclinometerProfile);
  return f;
}

std::string encode_compass_sentence(double heading_rad, double roll_rad, double pitch_rad) {
  double h = std::round(dsp::rad_to_deg(dsp::wrap_two_pi(heading_rad)) * 10.0) / 10.0;
  if (h >= 360.0) h = 0.0;
  char buf[48];
  std::snprintf(buf, sizeof buf, "%05.1f,%05.1f,%05.1f\r\n", h, dsp::rad_to_deg(roll_rad), dsp::rad_to_deg(pitch_rad));
  return buf;
}

std::optional<GpsReceiverSpec> gps_receiver_preset(std::string_view name) {
  GpsReceiverSpec r;
  if (name == "nmea2") return r;
  if (name == "nmea41") {
    r.talker = "GN";
    r.minute_decimals = 5;
    r.hdop_decimals = 2;
    r.satellites = 14;
    r.hdop = 0.78;
    r.rmc_motion = "0.011,";
    r.navigational_status = true;
    r.empty_without_fix = true;
    return r;
  }
  if (name == "high_precision") {
    r.talker = "GN";
    r.minute_decimals = 7;
    r.hdop_decimals = 2;
    r.altitude_decimals = 3;
    r.satellites = 24;
    r.hdop = 0.52;
    r.geoid_separation_m = -9.874;
    r.dgps = "1.0,0031";
    r.fix_quality = 4;
    r.converging_quality = 5;
    r.converging_s = 3.0;
    r.sends_rmc = false;
    r.empty_without_fix = true;
    return r;
  }
  return std::nullopt;
}

const std::vector<std::string>& gps_receiver_names() {
  static const std::vector<std::string> names = {"nmea2", "nmea41", "high_precision"};
  return names;
}

std::string encode_gga(const GpsReceiverSpec& r, double lat, double lon, double utc_s, int quality, double altitude_m) {
  std::string body = r.talker + "GGA," + nmea_time(utc_s) + ",";
  if (quality == 0 && r.empty_without_fix) {
    body += ",,,,0,00,99.99,,,,,,";
  } else {
    body += nmea_angle(lat, 2, 'N', 'S', r.minute_decimals) + "," + nmea_angle(lon, 3, 'E', 'W', r.minute_decimals);
    char counts[32];
    std::snprintf(counts, sizeof counts, ",%d,%02d,", quality, quality > 0 ? r.satellites : 0);
    body += counts + fixed(r.hdop, r.hdop_decimals) + "," + fixed(altitude_m, r.altitude_decimals) + ",M," +
            fixed(r.geoid_separation_m, r.altitude_decimals) + ",M," + (quality > 0 && !r.dgps.empty() ? r.dgps : ",");
  }
  return finish(body);
}

std::string encode_rmc(const GpsReceiverSpec& r, double lat, double lon, double utc_s, int quality) {
  std::string body = r.talker + "RMC," + nmea_time(utc_s) + (quality > 0 ? ",A," : ",V,");
  if (quality == 0 && r.empty_without_fix)
    body += ",,,,,";
  else
    body += nmea_angle(lat, 2, 'N', 'S', r.minute_decimals) + "," + nmea_angle(lon, 3, 'E', 'W', r.minute_decimals) +
            "," + r.rmc_motion;
  body += ",131226,,," + std::string(1, rmc_mode(quality));
  if (r.navigational_status) body += ",V";
  return finish(body);
}

std::string encode_gga(double lat, double lon, double utc_s, int quality, int satellites, double hdop,
                       double altitude_m) {
  GpsReceiverSpec r;
  r.satellites = satellites;
  r.hdop = hdop;
  return encode_gga(r, lat, lon, utc_s, quality, altitude_m);
}

std::string encode_rmc(double lat, double lon, double utc_s, bool valid) {
  return encode_rmc(GpsReceiverSpec{}, lat, lon, utc_s, valid ? 1 : 0);
}

}  // namespace nf::sim
