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

// The longest sentence the decoders take, from '$' to the LF: 102 characters. NMEA 0183 allows 82,
// but real receivers send more (a Trimble BX-960's high-precision GGA has 91 characters, a Skytraq
// S2525F8's PSTI 100); 102 is gpsd's NMEA_MAX (3.22), the limit the most widely used NMEA reader
// settled on for them. The one definition: split_nmea, the firmware's line buffers of the NMEA
// ports, the simulated host's line assembly and the fuzz target use it (docs/protocols.md).
inline constexpr std::size_t kNmeaMaxLength = 102;
// The longest sentence the instrument sends: the standard's 82, so that every listener reads it.
inline constexpr std::size_t kNmeaSendLength = 82;

struct NmeaSentence {
  std::string_view address;              // "GPGGA", "HEHDT", "PNSKCMD"
  std::vector<std::string_view> fields;  // after the address; views into the caller's line
};

// Splits one line (with or without its line end: LF, CR LF, or more CRs before the LF) whose
// checksum is present and right (either case of hex digits). Refuses a missing `$` ("start"), a
// line over kNmeaMaxLength characters counted with a CR LF ("length"), a character outside printable
// ASCII ("character"), a missing or malformed checksum or a wrong one ("checksum"), and an
// address that is not 2 to 8 letters or digits ("address").
Expected<NmeaSentence> split_nmea(std::string_view line);

// The two hex digits of the checksum of `body` (the text between `$` and `*`).
std::string nmea_checksum(std::string_view body);
// "$" body "*hh\r\n".
std::string finish_nmea(std::string_view body);

}  // namespace nf::dsp::protocol
