#include "dsp/protocol/output_sentence.hpp"

#include "dsp/common/calibration_limits.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "dsp/math/units.hpp"
#include "dsp/protocol/nmea.hpp"

namespace nf::dsp::protocol {
namespace {

// Heading in [0, 360) with 4 decimals (0.36 arcsec), rounded so that 359.99996 is sent as 0.0000.
std::string heading_field(double heading_rad) {
  double deg = rad_to_deg(wrap_two_pi(heading_rad));
  if (std::round(deg * 1e4) >= 360.0 * 1e4) deg = 0.0;
  char buf[16];
  std::snprintf(buf, sizeof buf, "%.4f", deg);
  return buf;
}

std::string fixed(double v, int decimals) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

// A field's text: no delimiter, checksum or reserved character of NMEA 0183 inside it.
std::string field_text(std::string_view s) {
  std::string out;
  out.reserve(s.size());
  for (const char c : s) {
    if (c == ',')
      out += ';';
    else if (c < 0x20 || c > 0x7E || c == '*' || c == '$' || c == '!' || c == '\\' || c == '^' || c == '~')
      out += ' ';
    else
      out += c;
  }
  return out;
}

}  // namespace

bool is_heading_talker(std::string_view t) {
  auto upper = [](char c) { return c >= 'A' && c <= 'Z'; };
  return t.size() == 2 && upper(t[0]) && upper(t[1]) && t[0] != 'P';
}

std::string format_hdt(std::optional<double> heading_rad, std::string_view talker) {
  const bool ok = heading_rad && std::isfinite(*heading_rad);
  const std::string_view t = is_heading_talker(talker) ? talker : kDefaultHeadingTalker;
  return finish_nmea(std::string(t) + "HDT," + (ok ? heading_field(*heading_rad) : std::string()) + ",T");
}

std::string format_heading_report(const HeadingReport& r) {
  const bool ok = r.heading_rad && r.sigma_rad && std::isfinite(*r.heading_rad) && std::isfinite(*r.sigma_rad) &&
                  *r.sigma_rad >= 0.0;
  std::string body = "PNSKHDG,";
  if (ok)
    body += heading_field(*r.heading_rad) + "," + fixed(rad_to_deg(*r.sigma_rad), 4);
  else
    body += ",";
  body += "," + std::string(r.state) + "," + std::to_string(r.fault_code);
  return finish_nmea(body);
}

std::string format_progress(const ProgressReport& r) {
  return finish_nmea("PNSKPRG," + std::string(r.state) + "," + std::to_string(r.position) + "," +
                     std::to_string(r.positions) + "," + fixed(std::max(0.0, r.seconds_left), 0) + "," +
                     field_text(r.calibration.substr(0, kMaxCalibrationIdLength)));
}

std::string format_command_refusal(std::string_view field, std::string_view reason) {
  // $ + body + *hh + CR LF within the standard's 82 characters.
  constexpr std::size_t kMaxBody = kNmeaSendLength - 6;
  std::string body = "PNSKNAK," + field_text(field.substr(0, 24)) + ",";
  body += field_text(reason.substr(0, kMaxBody > body.size() ? kMaxBody - body.size() : 0));
  return finish_nmea(body);
}

}  // namespace nf::dsp::protocol
