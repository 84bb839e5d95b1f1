#pragma once
// NMEA 0183 sentences: `$` address `,` fields `*` two hex digits of the XOR of everything between
// `$` and `*`, then CR LF. The GPS (GGA, RMC), the output port ($HEHDT and the project's $PNSK...
// sentences) and the host commands all use this framing (DESIGN.md "Serial protocols").

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "dsp/common/expected.hpp"

namespace nf::dsp::protocol {

inline constexpr std::size_t kNmeaMaxLength = 82;  // NMEA 0183: at most 82 characters with $ and CR LF

struct NmeaSentence {
  std::string_view address;              // "GPGGA", "HEHDT", "PNSKCMD"
  std::vector<std::string_view> fields;  // after the address; views into the caller's line
};

// Splits one line (with or without its CR LF) whose checksum is present and right. Refuses a
// missing `$` ("start"), a line over 82 characters ("length"), a character outside printable
// ASCII ("character"), a missing or malformed checksum or a wrong one ("checksum"), and an
// address that is not 2 to 8 letters or digits ("address").
Expected<NmeaSentence> split_nmea(std::string_view line);

// The two hex digits of the checksum of `body` (the text between `$` and `*`).
std::string nmea_checksum(std::string_view body);
// "$" body "*hh\r\n".
std::string finish_nmea(std::string_view body);

}  // namespace nf::dsp::protocol
