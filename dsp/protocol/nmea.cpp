#include "dsp/protocol/nmea.hpp"

#include <cstdint>

#include "dsp/protocol/text.hpp"

namespace nf::dsp::protocol {
namespace {

int hex_digit(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  return -1;
}

std::uint8_t xor_of(std::string_view s) {
  std::uint8_t x = 0;
  for (char c : s) x = static_cast<std::uint8_t>(x ^ static_cast<std::uint8_t>(c));
  return x;
}

}  // namespace

std::string nmea_checksum(std::string_view body) { return hex2(xor_of(body)).substr(2); }

std::string finish_nmea(std::string_view body) { return "$" + std::string(body) + "*" + nmea_checksum(body) + "\r\n"; }

Expected<NmeaSentence> split_nmea(std::string_view line) {
  if (!line.empty() && line.back() == '\n') line.remove_suffix(1);
  while (!line.empty() && line.back() == '\r') line.remove_suffix(1);  // CR CR LF: some receivers
  // kNmeaMaxLength with the CR LF: two fewer from '$' to the checksum.
  if (line.size() + 2 > kNmeaMaxLength)
    return make_error("length", std::to_string(line.size() + 2) + " characters with CR LF, expected at most " +
                                    std::to_string(kNmeaMaxLength));
  if (line.empty() || line[0] != '$')
    return make_error("start", "expected '$' at the start, got '" + printable(line) + "'");
  for (char c : line)
    if (static_cast<unsigned char>(c) < 0x20 || static_cast<unsigned char>(c) > 0x7E)
      return make_error("character", "non-printable character in '" + printable(line) + "'");
  const std::size_t star = line.rfind('*');
  if (star == std::string_view::npos || star + 3 != line.size())
    return make_error("checksum", "expected '*' and two hex digits at the end of '" + printable(line) + "'");
  const int hi = hex_digit(line[star + 1]), lo = hex_digit(line[star + 2]);
  if (hi < 0 || lo < 0)
    return make_error("checksum", "'" + std::string(line.substr(star + 1)) + "' is not two hex digits");
  const std::string_view body = line.substr(1, star - 1);
  const std::uint8_t computed = xor_of(body);
  if (computed != static_cast<std::uint8_t>(hi * 16 + lo))
    return make_error("checksum",
                      "received " + std::string(line.substr(star + 1)) + ", computed " + nmea_checksum(body));
  NmeaSentence s;
  std::size_t begin = 0;
  bool first = true;
  while (true) {
    const std::size_t comma = body.find(',', begin);
    const std::string_view field =
        body.substr(begin, comma == std::string_view::npos ? std::string_view::npos : comma - begin);
    if (first)
      s.address = field;
    else
      s.fields.push_back(field);
    first = false;
    if (comma == std::string_view::npos) break;
    begin = comma + 1;
  }
  if (s.address.size() < 2 || s.address.size() > 8)
    return make_error("address", "'" + printable(s.address) + "' is not a sentence address (2 to 8 characters)");
  for (char c : s.address)
    if (!((c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9')))
      return make_error("address",
                        "'" + printable(s.address) + "' is not a sentence address (upper-case letters, digits)");
  return s;
}

}  // namespace nf::dsp::protocol
