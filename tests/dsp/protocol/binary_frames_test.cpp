// FOG and inclinometer frames: the sensor encoders of sim/ against the firmware decoders, every
// single-bit error caught, lengths and headers refused with a reason, lost frames counted.

#include <cmath>
#include <cstdint>
#include <random>

#include <gtest/gtest.h>

#include "dsp/math/units.hpp"
#include "dsp/protocol/fog_frame.hpp"
#include "dsp/protocol/inclinometer_frame.hpp"
#include "sim/sensor_frames.hpp"

namespace nf::dsp::protocol {
namespace {

TEST(FogFrame, DecodesTheDesignLayout) {
  // rate = 12.2793 deg/h = 3410.916... e-6 deg/s -> raw 3411 (LSB 1e-6 deg/s).
  const std::uint8_t frame[19] = {0xEB, 0x90, 0x53, 0x0D, 0x00, 0x00,  // rate 3411
                                  0xC4, 0x09, 0x38, 0xFF, 0xB8, 0x0B,  // 25.00, -2.00, 30.00 C
                                  0x07, 0x78, 0x56, 0x34, 0x12, 0x2A, 0x00};
  std::uint8_t f[19];
  std::copy(frame, frame + 19, f);
  unsigned sum = 0;
  for (int i = 0; i < 18; ++i) sum += f[i];
  f[18] = static_cast<std::uint8_t>(sum % 255);
  const Expected<FogFrame> d = decode_fog_frame(f, 19);
  ASSERT_TRUE(d) << d.error().message;
  EXPECT_NEAR(rad_to_deg(d->rate_radps), 3411e-6, 1e-15);
  EXPECT_DOUBLE_EQ(d->t1_c, 25.0);
  EXPECT_DOUBLE_EQ(d->t2_c, -2.0);
  EXPECT_DOUBLE_EQ(d->t_circuit_c, 30.0);
  EXPECT_TRUE(d->healthy());
  EXPECT_EQ(d->aux, 0x12345678u);
  EXPECT_EQ(d->counter, 0x2A);
}

TEST(FogFrame, RoundTripsThroughTheSensorEncoderToTheLsb) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> rate(-deg_to_rad(500.0), deg_to_rad(500.0));
  for (int i = 0; i < 2000; ++i) {
    sim::FogFrameValues v;
    v.rate_radps = rate(rng);
    v.t1_c = -40.0 + i * 0.05;
    v.counter = static_cast<std::uint8_t>(i);
    v.status = static_cast<std::uint8_t>(i & 7);
    const auto bytes = sim::encode_fog_frame(v);
    const Expected<FogFrame> d = decode_fog_frame(bytes.data(), bytes.size());
    ASSERT_TRUE(d) << d.error().message;
    EXPECT_LE(std::abs(rad_to_deg(d->rate_radps - v.rate_radps)), 0.5e-6 + 1e-12);
    EXPECT_NEAR(d->t1_c, v.t1_c, 0.005 + 1e-9);
    EXPECT_EQ(d->counter, v.counter);
    EXPECT_EQ(d->healthy(), (i & 7) == 7);
  }
}

TEST(FogFrame, EverySingleBitErrorIsRefused) {
  sim::FogFrameValues v;
  v.rate_radps = deg_to_rad(12.28 / 3600.0);
  const auto good = sim::encode_fog_frame(v);
  for (std::size_t byte = 0; byte < good.size(); ++byte)
    for (int bit = 0; bit < 8; ++bit) {
      auto bad = good;
      bad[byte] = static_cast<std::uint8_t>(bad[byte] ^ (1u << bit));
      const Expected<FogFrame> d = decode_fog_frame(bad.data(), bad.size());
      ASSERT_FALSE(d) << "byte " << byte << " bit " << bit;
      EXPECT_EQ(d.error().field, byte < 2 ? "header" : "checksum");
    }
}

TEST(FogFrame, RefusesWrongLengthsWithTheExpectedLength) {
  const auto good = sim::encode_fog_frame({});
  for (std::size_t n : {0u, 1u, 18u, 20u}) {
    const Expected<FogFrame> d = decode_fog_frame(good.data(), n);
    ASSERT_FALSE(d);
    EXPECT_EQ(d.error().field, "length");
    EXPECT_NE(d.error().message.find("expected 19"), std::string::npos) << d.error().message;
  }
  EXPECT_FALSE(decode_fog_frame(nullptr, 19));
}

TEST(FogCounterTracker, CountsGapsAcrossTheWrap) {
  FogCounterTracker t;
  EXPECT_EQ(t.observe(250), 0u);
  EXPECT_EQ(t.observe(251), 0u);
  EXPECT_EQ(t.observe(254), 2u);  // 252, 253 lost
  EXPECT_EQ(t.observe(1), 2u);    // 255, 0 lost across the wrap
  EXPECT_EQ(t.observe(2), 0u);
  EXPECT_EQ(t.lost(), 4u);
  EXPECT_EQ(t.observe(2), 0u);  // a repeat is not a gap of 255
  EXPECT_EQ(t.resyncs(), 1u);
  EXPECT_EQ(t.frames(), 6u);
  EXPECT_EQ(t.lost(), 4u);
}

TEST(InclinometerFrame, RoundTripsToTheResolution) {
  for (double pitch_deg : {-15.0, -4.0, 0.0, 0.00001, 3.99999, 15.0, 59.9}) {
    sim::InclinometerFrameValues v;
    v.pitch_rad = deg_to_rad(pitch_deg);
    v.roll_rad = deg_to_rad(-pitch_deg / 2);
    v.temperature_c = -12.34;
    const auto bytes = sim::encode_inclinometer_frame(v);
    const Expected<InclinometerFrame> d = decode_inclinometer_frame(bytes.data(), bytes.size());
    ASSERT_TRUE(d) << d.error().message;
    EXPECT_NEAR(rad_to_deg(d->pitch_rad), pitch_deg, 0.5e-5 + 1e-12);
    EXPECT_NEAR(rad_to_deg(d->roll_rad), -pitch_deg / 2, 0.5e-5 + 1e-12);
    EXPECT_NEAR(d->temperature_c, -12.34, 1e-9);
  }
}

TEST(InclinometerFrame, TheFormatSpansMinus30ToPlus137Degrees) {
  // raw u24 with 3000000 at 0 deg: the sensor saturates at raw 0 (-30 deg) and 2^24 - 1 (+137.77 deg).
  sim::InclinometerFrameValues v;
  v.pitch_rad = deg_to_rad(-45.0);
  const auto bytes = sim::encode_inclinometer_frame(v);
  const Expected<InclinometerFrame> d = decode_inclinometer_frame(bytes.data(), bytes.size());
  ASSERT_TRUE(d) << d.error().message;
  EXPECT_NEAR(rad_to_deg(d->pitch_rad), -30.0, 1e-9);
}

TEST(InclinometerFrame, RefusesAnglesBeyondNinetyDegrees) {
  sim::InclinometerFrameValues v;
  v.roll_rad = deg_to_rad(120.0);
  const auto bytes = sim::encode_inclinometer_frame(v);
  const Expected<InclinometerFrame> d = decode_inclinometer_frame(bytes.data(), bytes.size());
  ASSERT_FALSE(d);
  EXPECT_EQ(d.error().field, "y");
}

TEST(InclinometerFrame, EverySingleBitErrorIsRefused) {
  const auto good = sim::encode_inclinometer_frame({});
  for (std::size_t byte = 0; byte < good.size(); ++byte)
    for (int bit = 0; bit < 8; ++bit) {
      auto bad = good;
      bad[byte] = static_cast<std::uint8_t>(bad[byte] ^ (1u << bit));
      EXPECT_FALSE(decode_inclinometer_frame(bad.data(), bad.size())) << "byte " << byte << " bit " << bit;
    }
}

}  // namespace
}  // namespace nf::dsp::protocol
