#include "dsp/protocol/host_command.hpp"

#include <cmath>
#include <string>
#include <vector>

#include "dsp/common/calibration_limits.hpp"
#include "dsp/math/units.hpp"
#include "dsp/protocol/nmea.hpp"
#include "dsp/protocol/output_sentence.hpp"
#include "dsp/protocol/text.hpp"

namespace nf::dsp::protocol {
namespace {

Error bad(const char* field, std::string_view value, const std::string& expected) {
  return make_error(field, "'" + printable(value) + "': expected " + expected);
}

Error arity(const char* verb, std::size_t got, const char* expected) {
  return make_error(std::string(verb), std::to_string(got) + " arguments, expected " + expected);
}

Expected<std::optional<double>> dwell(const std::vector<std::string_view>& f, std::size_t at) {
  if (f.size() <= at) return std::optional<double>();
  const std::optional<double> d = parse_decimal(f[at]);
  if (!d || *d < kMinDwellS || *d > kMaxDwellS) return bad("SEEK.dwell_s", f[at], "a dwell of 1 to 3600 s");
  return std::optional<double>(*d);
}

Expected<HostCommand> seek(const std::vector<std::string_view>& f) {
  // f[0] is "SEEK".
  if (f.size() < 2) return arity("SEEK", 0, "a mode: 2POS, 4POS or NPOS,<n>");
  HostCommand c;
  c.kind = HostCommandKind::Seek;
  std::size_t dwell_at = 2;
  if (f[1] == "2POS") {
    c.mode = SeekMode::TwoPosition;
    c.positions = 2;
  } else if (f[1] == "4POS") {
    c.mode = SeekMode::FourPosition;
    c.positions = 4;
  } else if (f[1] == "NPOS") {
    if (f.size() < 3) return arity("SEEK", f.size() - 1, "NPOS,<n>[,<dwell s>]");
    const std::optional<long> n = parse_count(f[2]);
    if (!n || *n < 3 || *n > 36) return bad("SEEK.positions", f[2], "3 to 36 positions");
    c.mode = SeekMode::NPosition;
    c.positions = static_cast<int>(*n);
    dwell_at = 3;
  } else {
    return bad("SEEK.mode", f[1], "2POS, 4POS or NPOS");
  }
  if (f.size() > dwell_at + 1) return arity("SEEK", f.size() - 1, "a mode and an optional dwell");
  auto d = dwell(f, dwell_at);
  if (!d) return d.error();
  c.dwell_s = *d;
  return c;
}

Expected<double> angle(std::string_view value, std::string_view hemi, const char* field, const char* hemi_field,
                       char positive, char negative, double max_deg) {
  const std::optional<double> v = parse_decimal(value);
  if (!v || *v < 0.0 || *v > max_deg)
    return bad(field, value, "decimal degrees 0 to " + std::to_string(static_cast<int>(max_deg)));
  if (hemi.size() != 1 || (hemi[0] != positive && hemi[0] != negative))
    return bad(hemi_field, hemi, std::string("'") + positive + "' or '" + negative + "'");
  return deg_to_rad(hemi[0] == positive ? *v : -*v);
}

Expected<HostCommand> position(const std::vector<std::string_view>& f) {
  if (f.size() != 5) return arity("POS", f.size() - 1, "4: <lat deg>,<N|S>,<lon deg>,<E|W>");
  auto lat = angle(f[1], f[2], "POS.latitude", "POS.latitude_hemisphere", 'N', 'S', 90.0);
  if (!lat) return lat.error();
  auto lon = angle(f[3], f[4], "POS.longitude", "POS.longitude_hemisphere", 'E', 'W', 180.0);
  if (!lon) return lon.error();
  HostCommand c;
  c.kind = HostCommandKind::Position;
  c.latitude_rad = *lat;
  c.longitude_rad = *lon;
  return c;
}

Expected<HostCommand> calibration(const std::vector<std::string_view>& f) {
  if (f.size() != 3 && f.size() != 5)
    return arity("PNSKCAL", f.size(),
                 "3 or 5: <id>,<index offset deg>,<scale factor ppm>[,<offset sigma arcsec>,<scale sigma ppm>]");
  if (!valid_calibration_id(f[0])) return bad("PNSKCAL.id", f[0], "1 to 16 letters, digits, '.', '_' or '-'");
  const std::optional<double> offset = parse_decimal(f[1]);
  if (!offset || !valid_index_offset_deg(*offset)) return bad("PNSKCAL.index_offset_deg", f[1], "degrees 0 to 360");
  const std::optional<double> ppm = parse_decimal(f[2]);
  if (!ppm || !valid_scale_factor_ppm(*ppm)) return bad("PNSKCAL.scale_factor_ppm", f[2], "-5000 to 5000 ppm");
  HostCommand c;
  c.kind = HostCommandKind::Calibration;
  c.calibration_id = std::string(f[0]);
  c.index_offset_rad = deg_to_rad(*offset);
  c.scale_factor_ppm = *ppm;
  if (f.size() == 5) {
    const std::optional<double> so = parse_decimal(f[3]);
    if (!so || *so < 0.0 || *so > 3600.0) return bad("PNSKCAL.sigma_offset_arcsec", f[3], "0 to 3600 arcsec");
    const std::optional<double> sk = parse_decimal(f[4]);
    if (!sk || *sk < 0.0 || *sk > kMaxScaleFactorPpm)
      return bad("PNSKCAL.sigma_scale_factor_ppm", f[4], "0 to 5000 ppm");
    c.sigma_index_offset_rad = arcsec_to_rad(*so);
    c.sigma_scale_factor_ppm = *sk;
  }
  return c;
}

Expected<HostCommand> talker(const std::vector<std::string_view>& f) {
  if (f.size() != 2) return arity("TALKER", f.size() - 1, "1: the talker, e.g. HC");
  if (!is_heading_talker(f[1])) return bad("TALKER.talker", f[1], "two upper-case letters, not P... (HE, HC, GP, IN)");
  HostCommand c;
  c.kind = HostCommandKind::Talker;
  c.talker = std::string(f[1]);
  return c;
}

}  // namespace

Expected<HostCommand> parse_host_command(std::string_view line) {
  const Expected<NmeaSentence> s = split_nmea(line);
  if (!s) return s.error();
  if (s->address == "PNSKCAL") return calibration(s->fields);
  if (s->address != "PNSKCMD")
    return make_error("address", "'" + std::string(s->address) + "' is neither PNSKCMD nor PNSKCAL");
  const std::vector<std::string_view>& f = s->fields;
  if (f.empty() || f[0].empty()) return make_error("command", "expected SEEK, POS, ABORT, STATUS or TALKER");
  if (f[0] == "SEEK") return seek(f);
  if (f[0] == "POS") return position(f);
  if (f[0] == "TALKER") return talker(f);
  if (f[0] == "ABORT" || f[0] == "STATUS") {
    if (f.size() != 1) return arity(f[0] == "ABORT" ? "ABORT" : "STATUS", f.size() - 1, "none");
    HostCommand c;
    c.kind = f[0] == "ABORT" ? HostCommandKind::Abort : HostCommandKind::Status;
    return c;
  }
  return bad("command", f[0], "SEEK, POS, ABORT, STATUS or TALKER");
}

}  // namespace nf::dsp::protocol
