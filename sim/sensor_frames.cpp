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

std::uint32_t temp16(double c) { return static_cast<std::uint32_t>(round_saturate(c * 100.0, -32768, 32767)) & 0xFFFFu; }

// ddmm.mmmm / dddmm.mmmm with hemisphere.
std::string nmea_angle(double rad, int degree_digits, char positive, char negative) {
  const double deg = std::abs(dsp::rad_to_deg(rad));
  long ten_thousandths_of_minute = std::lround(deg * 60.0 * 1e4);
  const long d = ten_thousandths_of_minute / (60L * 10000L);
  const double minutes = static_cast<double>(ten_thousandths_of_minute - d * 60L * 10000L) / 1e4;
  char buf[32];
  std::snprintf(buf, sizeof buf, "%0*ld%07.4f,%c", degree_digits, d, minutes, rad < 0 ? negative : positive);
  return buf;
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

std::array<std::uint8_t, ref::kInclinometerProfile.frame_len> encode_inclinometer_frame(const InclinometerFrameValues& v) {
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

std::string encode_gga(double lat, double lon, double utc_s, int quality, int satellites, double hdop, double altitude_m) {
  char tail[64];
  std::snprintf(tail, sizeof tail, ",%d,%02d,%.1f,%.1f,M,0.0,M,,", quality, satellites, hdop, altitude_m);
  return finish("GPGGA," + nmea_time(utc_s) + "," + nmea_angle(lat, 2, 'N', 'S') + "," + nmea_angle(lon, 3, 'E', 'W') + tail);
}

std::string encode_rmc(double lat, double lon, double utc_s, bool valid) {
  return finish("GPRMC," + nmea_time(utc_s) + (valid ? ",A," : ",V,") + nmea_angle(lat, 2, 'N', 'S') + "," +
                nmea_angle(lon, 3, 'E', 'W') + ",0.0,0.0,131226,,,A");
}

}  // namespace nf::sim
