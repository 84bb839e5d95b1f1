#pragma once
// Sentences the instrument sends on its output port (DESIGN.md "Serial protocols", docs/protocols.md):
//   $HEHDT,<heading deg>,T*hh            standard true heading; the heading field is empty when
//                                        there is no valid heading. The talker (HE, the talker of a
//                                        north-seeking gyro) is selectable: $HCHDT, $GPHDT, ...
//   $PNSKHDG,<heading deg>,<1-sigma deg>,<state>,<fault code>*hh
//                                        the project's sentence: the heading always with its 1-sigma,
//                                        the workflow state and a fault code (0 none)
//   $PNSKPRG,<state>,<position>,<positions>,<seconds left>,<calibration>*hh
//                                        progress while seeking, once per second, with the name of
//                                        the installation calibration in use ("NONE": none)
//   $PNSKNAK,<field>,<reason>*hh         a host command refused: the field the parser named
//                                        ("SEEK.dwell_s", "checksum") and what was expected

#include <optional>
#include <string>
#include <string_view>

namespace nf::dsp::protocol {

struct HeadingReport {
  std::optional<double> heading_rad;  // absent: no valid heading (then the sigma is absent too)
  std::optional<double> sigma_rad;
  std::string_view state;  // workflow state name, upper case, e.g. "DONE", "FAULT"
  int fault_code = 0;
};

// The heading sentence's talker: HE by default (a north-seeking gyro). Clients differ in what they
// read: gpsd 3.22 drops HE and reads HC, GP, IN, GN (docs/protocols.md), Signal K reads any.
inline constexpr std::string_view kDefaultHeadingTalker = "HE";
// A talker the heading sentence may carry: two upper-case letters, the first not P (an address
// beginning with P is a proprietary sentence, $P<maker>..., not a talker's).
bool is_heading_talker(std::string_view talker);

// $<talker>HDT,<heading>,T; a talker that is not is_heading_talker() is sent as HE (the sentence
// stays well-formed whatever the caller passed).
std::string format_hdt(std::optional<double> heading_rad, std::string_view talker = kDefaultHeadingTalker);
// A heading without its sigma is sent as no heading: never a heading without its validity.
std::string format_heading_report(const HeadingReport& report);

struct ProgressReport {
  std::string_view state;  // e.g. "DWELL", "TURN", "COARSE"
  int position = 0;        // 1-based, 0 before the first
  int positions = 0;
  double seconds_left = 0.0;
  std::string_view calibration = "NONE";  // the installation calibration's id
};
std::string format_progress(const ProgressReport& report);

// The refusal's text made fit for a sentence field: commas become ';', NMEA's reserved characters
// and anything not printable ASCII become ' ', and the reason is cut so that the sentence stays
// within kNmeaSendLength (82) characters.
std::string format_command_refusal(std::string_view field, std::string_view reason);

}  // namespace nf::dsp::protocol
