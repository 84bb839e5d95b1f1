// libFuzzer target: NMEA framing, GPS, compass and host-command parsers on arbitrary text. They
// must refuse or parse without reading outside the buffer (ASan), and what they accept must hold.

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "dsp/protocol/compass_sentence.hpp"
#include "dsp/protocol/gps_sentence.hpp"
#include "dsp/protocol/host_command.hpp"
#include "dsp/protocol/nmea.hpp"
#include "dsp/protocol/output_sentence.hpp"

namespace p = nf::dsp::protocol;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  const std::string_view line(text);
  if (auto s = p::split_nmea(line)) {
    // A sentence that splits has a right checksum: re-framing its body reproduces it, up to the
    // case of the hex digits and the line end.
    std::string body(s->address);
    for (std::string_view f : s->fields) body += "," + std::string(f);
    const std::string again = p::finish_nmea(body);
    if (!p::split_nmea(again)) __builtin_trap();
    if (again.size() > line.size() + 2) __builtin_trap();
    // Nothing longer than the one limit splits (counted with one CR LF, as again is).
    if (again.size() > p::kNmeaMaxLength) __builtin_trap();
  }
  if (auto g = p::decode_gps_sentence(line)) {
    if (g->latitude_rad && !(std::abs(*g->latitude_rad) <= 1.5707963268)) __builtin_trap();
    if (g->longitude_rad && !(std::abs(*g->longitude_rad) <= 3.1415926536)) __builtin_trap();
    if (g->valid && !(g->latitude_rad && g->longitude_rad)) __builtin_trap();
    // valid is the fix-quality table's verdict, and the quality one of its codes.
    if (g->quality < 0 || g->quality > 9) __builtin_trap();
    if (g->valid != (p::fix_quality_usable(g->quality) && g->latitude_rad && g->longitude_rad)) __builtin_trap();
    if (g->mode && std::string_view("ADEFMNPRS").find(*g->mode) == std::string_view::npos) __builtin_trap();
  }
  if (auto c = p::decode_compass_sentence(line)) {
    if (!(c->heading_rad >= 0.0 && c->heading_rad < 6.2831853072)) __builtin_trap();
  }
  if (auto h = p::parse_host_command(line)) {
    if (h->dwell_s && !(*h->dwell_s >= p::kMinDwellS && *h->dwell_s <= p::kMaxDwellS)) __builtin_trap();
    if (h->kind == p::HostCommandKind::Seek && (h->positions < 2 || h->positions > 36)) __builtin_trap();
    if (h->kind == p::HostCommandKind::Talker && !p::is_heading_talker(h->talker)) __builtin_trap();
  }
  return 0;
}
