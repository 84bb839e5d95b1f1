#pragma once
// The bytes the sensors send (DESIGN.md "Serial protocols"): the encoders of what dsp/protocol
// decodes, for the tests, the RTL testbenches and the virtual platform. Values are rounded to the
// protocol's LSB and saturated to its range, as a sensor would.

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "refmodel/serial/frame_profile.hpp"

namespace nf::sim {

// Any profile's frame: writes the header and the checksum into frame[0 .. p.frame_len) around the
// payload already there.
void seal_frame(std::uint8_t* frame, const ref::FrameProfile& p);

struct FogFrameValues {
  double rate_radps = 0.0;
  double t1_c = 25.0, t2_c = 25.0, t_circuit_c = 30.0;
  std::uint8_t status = 0x07;  // light source ok, loop locked, self-test ok
  std::uint32_t aux = 0;
  std::uint8_t counter = 0;
};
std::array<std::uint8_t, ref::kFogProfile.frame_len> encode_fog_frame(const FogFrameValues& v);

struct InclinometerFrameValues {
  double pitch_rad = 0.0, roll_rad = 0.0;
  double temperature_c = 25.0;
  std::uint8_t status = 0;
};
std::array<std::uint8_t, ref::kInclinometerProfile.frame_len> encode_inclinometer_frame(
    const InclinometerFrameValues& v);

// "hhh.h,rrr.r,ppp.p\r\n"
std::string encode_compass_sentence(double heading_rad, double roll_rad, double pitch_rad);

// What a GPS receiver's GGA and RMC look like (docs/simulation.md "GPS receiver"): talker, decimals,
// NMEA version, the fix quality it reports. The presets (gps_receiver_preset) are the formats the
// decoder must take from real receivers; every number here is a field of the sentence.
struct GpsReceiverSpec {
  std::string talker = "GP";  // GP, GN, BD, ...
  int minute_decimals = 4;    // ddmm.mmmm
  int hdop_decimals = 1;
  int altitude_decimals = 1;
  int satellites = 9;  // with a fix (0 without)
  double hdop = 0.9;
  double geoid_separation_m = 0.0;     // GGA field 11, printed with altitude_decimals
  std::string dgps;                    // GGA's DGPS age and station id, e.g. "1.0,0031" (empty: both empty)
  int fix_quality = 1;                 // GGA quality with a fix (the RMC mode follows it: 1 A, 2 D, 4 R, 5 F, 6 E)
  int converging_quality = 0;          // when not 0, the quality for the first converging_s after the first fix
  double converging_s = 0.0;           //   (an RTK receiver's float solution, 5, before it fixes, 4)
  std::string rmc_motion = "0.0,0.0";  // RMC speed and course fields
  bool navigational_status = false;    // NMEA 4.1 RMC: the navigational status field (V, not given)
  bool sends_rmc = true;               // false: GGA only (an RTK rover configured for GGA, as NTRIP casters want)
  bool empty_without_fix = false;      // without a fix: empty position fields (else the site, quality 0, status V)
};

// "nmea2": a GPS-only NMEA 2.3 receiver (GP talker, 4-decimal minutes; the default).
// "nmea41": a multi-GNSS NMEA 4.10 receiver (u-blox M8/M9 style: GN talker, 5-decimal minutes,
//   RMC with mode and navigational status, empty fields without a fix).
// "high_precision": an RTK rover (GN talker, 7-decimal minutes, 3-decimal altitude, DGPS age and
//   station id, quality 5 for 3 s then 4) sending GGA only: 89 characters at 39.1 N 116.3 E, over
//   NMEA's 82 like the Trimble BX-960's 91, so that a decoder held to 82 gets no position at all.
std::optional<GpsReceiverSpec> gps_receiver_preset(std::string_view name);
const std::vector<std::string>& gps_receiver_names();

// NMEA GGA and RMC of a receiver for a fix at latitude/longitude (radians), UTC seconds of day, with
// a GGA fix quality (0: no fix; RMC status V).
std::string encode_gga(const GpsReceiverSpec& receiver, double latitude_rad, double longitude_rad, double utc_s,
                       int quality, double altitude_m);
std::string encode_rmc(const GpsReceiverSpec& receiver, double latitude_rad, double longitude_rad, double utc_s,
                       int quality);
// The same from the default receiver ("nmea2").
std::string encode_gga(double latitude_rad, double longitude_rad, double utc_s, int quality = 1, int satellites = 9,
                       double hdop = 0.9, double altitude_m = 50.0);
std::string encode_rmc(double latitude_rad, double longitude_rad, double utc_s, bool valid = true);

}  // namespace nf::sim
