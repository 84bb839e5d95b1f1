#include "apps/northfinder/summary_file.hpp"

#include <gtest/gtest.h>

#include "dsp/math/units.hpp"

namespace nf::app {
namespace {

// Parses `text` and returns the one-line message of the InputError it must raise.
std::string error_of(const std::string& text) {
  try {
    read_position_summary(JsonFile::parse("s.json", text));
  } catch (const InputError& e) {
    return e.one_line();
  }
  return "no error";
}

const char* kGood = R"({
  "latitude_deg": 39.1,
  "coarse_heading_deg": 1.5,
  "positions": [
    {"dial_deg": 0, "pitch_deg": 4, "roll_deg": -3, "duration_s": 60,
     "rate_dph": {"y": 12.28, "x": 0.45}, "sigma_dph": {"y": 0.004}},
    {"dial_deg": 179.98, "pitch_deg": 4, "roll_deg": -3, "duration_s": 60,
     "rate_dph": {"y": -12.29}}
  ]
})";

TEST(SummaryFile, ReadsTheDocumentedFormat) {
  const PositionSummary s = read_position_summary(JsonFile::parse("s.json", kGood));
  ASSERT_EQ(s.positions.size(), 2u);
  EXPECT_NEAR(*s.latitude_rad, dsp::deg_to_rad(39.1), 1e-15);
  EXPECT_NEAR(*s.coarse_heading_rad, dsp::deg_to_rad(1.5), 1e-15);
  const dsp::PositionMeasurement& p = s.positions[0];
  EXPECT_NEAR(p.pitch_rad, dsp::deg_to_rad(4.0), 1e-15);
  EXPECT_NEAR(*p.rate_radps[1], dsp::dph_to_radps(12.28), 1e-18);
  EXPECT_NEAR(*p.rate_radps[0], dsp::dph_to_radps(0.45), 1e-18);
  EXPECT_FALSE(p.rate_radps[2].has_value());
  EXPECT_NEAR(*p.sigma_radps[1], dsp::dph_to_radps(0.004), 1e-20);
  EXPECT_FALSE(s.positions[1].sigma_radps[1].has_value());
  EXPECT_NEAR(s.positions[1].dial_rad, dsp::deg_to_rad(179.98), 1e-15);
}

TEST(SummaryFile, RoundTripsThroughJson) {
  const PositionSummary s = read_position_summary(JsonFile::parse("s.json", kGood));
  const PositionSummary t = read_position_summary(JsonFile::parse("t.json", position_summary_to_json(s).dump()));
  ASSERT_EQ(t.positions.size(), s.positions.size());
  for (std::size_t i = 0; i < s.positions.size(); ++i) {
    EXPECT_NEAR(t.positions[i].dial_rad, s.positions[i].dial_rad, 1e-15);
    EXPECT_EQ(t.positions[i].rate_radps[1].has_value(), s.positions[i].rate_radps[1].has_value());
    EXPECT_NEAR(*t.positions[i].rate_radps[1], *s.positions[i].rate_radps[1], 1e-18);
  }
}

TEST(SummaryFile, ErrorsNameFileLineAndField) {
  EXPECT_EQ(error_of("{\"positions\": [\n  {\"dial_deg\": \"zero\"}]}"),
            "s.json:2: positions[0].dial_deg: expected a number, got a string");
  EXPECT_EQ(error_of("{\"positions\": [\n {\"dial_deg\": 0,\n \"pitch_dg\": 4}]}"),
            "s.json:3: positions[0].pitch_dg: unknown field (expected one of: dial_deg, pitch_deg, roll_deg, "
            "duration_s, mid_time_s, rate_dph, sigma_dph)");
  EXPECT_EQ(error_of("{\"positions\": [\n {\"dial_deg\": 0, \"roll_deg\": 0, \"duration_s\": 1,\n"
                     "  \"rate_dph\": {\"y\": 1}}]}"),
            "s.json:2: positions[0].pitch_deg: missing (required)");
  EXPECT_EQ(error_of("{\"latitude_deg\": 95, \"positions\": []}"),
            "s.json:1: latitude_deg: expected an angle within +-90 deg");
  EXPECT_EQ(error_of("{\"positions\": []}"), "s.json:1: positions: expected at least one position");
  EXPECT_EQ(error_of("{\"positions\": [{\"dial_deg\": 0, \"pitch_deg\": 0, \"roll_deg\": 0, \"duration_s\": 0,"
                     " \"rate_dph\": {\"y\": 1}}]}"),
            "s.json:1: positions[0].duration_s: expected a duration > 0 s");
  EXPECT_EQ(error_of("{\"positions\": [{\"dial_deg\": 0, \"pitch_deg\": 0, \"roll_deg\": 0, \"duration_s\": 1,"
                     " \"rate_dph\": {}}]}"),
            "s.json:1: positions[0].rate_dph: expected at least one of x, y, z");
  EXPECT_EQ(error_of("{\"positions\": [{\"dial_deg\": 0, \"pitch_deg\": 0, \"roll_deg\": 0, \"duration_s\": 1,"
                     " \"rate_dph\": {\"y\": 1}, \"sigma_dph\": {\"x\": 0.1}}]}"),
            "s.json:1: positions[0].sigma_dph.x: a sigma for an axis with no rate_dph.x");
  EXPECT_EQ(error_of("{\"positions\": 3}"), "s.json:1: positions: expected an array, got a number");
}

TEST(SummaryFile, SyntaxErrorsGiveTheLine) {
  const std::string msg = error_of("{\n  \"latitude_deg\": 39.1,\n  \"positions\": [\n    {\"dial_deg\": 0,,}\n  ]\n}");
  EXPECT_EQ(msg.rfind("s.json:4: not valid JSON", 0), 0u) << msg;
}

}  // namespace
}  // namespace nf::app
