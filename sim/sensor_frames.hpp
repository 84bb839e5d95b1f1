#pragma once
// The bytes the sensors send (DESIGN.md "Serial protocols"): the encoders of what dsp/protocol
// decodes, for the tests, the RTL testbenches and the virtual platform. Values are rounded to the
// protocol's LSB and saturated to its range, as a sensor would.

#include <array>
#include <cstdint>
#include <string>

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
std::array<std::uint8_t, ref::kInclinometerProfile.frame_len> encode_inclinometer_frame(const InclinometerFrameValues& v);

// "hhh.h,rrr.r,ppp.p\r\n"
std::string encode_compass_sentence(double heading_rad, double roll_rad, double pitch_rad);

// NMEA GGA and RMC for a fix at latitude/longitude (radians), UTC seconds of day.
std::string encode_gga(double latitude_rad, double longitude_rad, double utc_s, int quality = 1, int satellites = 9,
                       double hdop = 0.9, double altitude_m = 50.0);
std::string encode_rmc(double latitude_rad, double longitude_rad, double utc_s, bool valid = true);

}  // namespace nf::sim
