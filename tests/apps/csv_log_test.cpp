#include "apps/northfinder/csv_log.hpp"

#include <gtest/gtest.h>

#include <sstream>

#include "apps/northfinder/input_error.hpp"
#include "dsp/math/units.hpp"

namespace nf::app {
namespace {

std::string error_of(const std::string& text) {
  try {
    parse_csv_log("log.csv", text);
  } catch (const InputError& e) {
    return e.one_line();
  }
  return "no error";
}

TEST(CsvLog, ReadsColumnsInAnyOrderAndReportsIgnoredOnes) {
  const CsvLog c = parse_csv_log("log.csv",
                                 "# a comment\n"
                                 "gy_dph,t_s,temp_c,dial_deg,pitch_deg,roll_deg\n"
                                 "12.5,0.000,25.0,0,4,-3\n"
                                 "\n"
                                 "12.6,0.001,25.0,0,4,-3\n");
  ASSERT_EQ(c.log.size(), 2u);
  EXPECT_TRUE(c.log.has(dsp::GyroAxis::Y));
  EXPECT_FALSE(c.log.has(dsp::GyroAxis::X));
  EXPECT_NEAR(c.log.rate_radps[1][1], dsp::dph_to_radps(12.6), 1e-18);
  EXPECT_NEAR(c.log.pitch_rad[0], dsp::deg_to_rad(4.0), 1e-15);
  EXPECT_EQ(c.ignored_columns, std::vector<std::string>{"temp_c"});
  EXPECT_EQ(c.lines, (std::vector<int>{3, 5}));
}

TEST(CsvLog, ErrorsNameLineAndColumn) {
  EXPECT_EQ(error_of(""), "log.csv: empty file (expected a header line of column names)");
  EXPECT_EQ(error_of("t_s,dial_deg,pitch_deg,gy_dph\n0,0,0,1\n").rfind("log.csv:1: roll_deg: missing column", 0), 0u);
  EXPECT_EQ(error_of("t_s,dial_deg,pitch_deg,roll_deg\n0,0,0,0\n").rfind("log.csv:1: gy_dph: missing column", 0), 0u);
  EXPECT_EQ(error_of("t_s,dial_deg,pitch_deg,roll_deg,gy_dph\n0,0,0,0,1\n0.1,0,0,0\n"),
            "log.csv:3: expected 5 values (as the header), got 4");
  EXPECT_EQ(error_of("t_s,dial_deg,pitch_deg,roll_deg,gy_dph\n0,0,0,0,1\n0.1,0,abc,0,1\n"),
            "log.csv:3: pitch_deg: expected a finite number, got 'abc'");
  EXPECT_EQ(error_of("t_s,dial_deg,pitch_deg,roll_deg,gy_dph\n0,0,0,0,nan\n"),
            "log.csv:2: gy_dph: expected a finite number, got 'nan'");
  EXPECT_EQ(error_of("t_s,dial_deg,pitch_deg,roll_deg,gy_dph\n0.2,0,0,0,1\n0.1,0,0,0,1\n"),
            "log.csv:3: t_s: time must increase (previous row 0.2, this row 0.1)");
  EXPECT_EQ(error_of("t_s,dial_deg,pitch_deg,roll_deg,gy_dph\n"), "log.csv:1: no data rows after the header");
}

TEST(CsvLog, WriteThenReadRoundTrips) {
  dsp::SampleLog log;
  for (int i = 0; i < 5; ++i) {
    log.t_s.push_back(0.001 * i);
    log.dial_rad.push_back(dsp::deg_to_rad(45.0 + 0.001 * i));
    log.pitch_rad.push_back(dsp::deg_to_rad(4.0));
    log.roll_rad.push_back(dsp::deg_to_rad(-3.0));
    log.rate_radps[0].push_back(dsp::dph_to_radps(0.45 + i));
    log.rate_radps[1].push_back(dsp::dph_to_radps(12.28 - i));
  }
  std::ostringstream out;
  write_csv_log(out, log);
  const CsvLog back = parse_csv_log("x.csv", out.str());
  ASSERT_EQ(back.log.size(), 5u);
  EXPECT_FALSE(back.log.has(dsp::GyroAxis::Z));
  for (int i = 0; i < 5; ++i) {
    EXPECT_NEAR(back.log.t_s[i], log.t_s[i], 1e-9);
    EXPECT_NEAR(back.log.dial_rad[i], log.dial_rad[i], 1e-10);
    EXPECT_NEAR(back.log.rate_radps[0][i], log.rate_radps[0][i], 1e-9 * std::abs(log.rate_radps[0][i]));
    EXPECT_NEAR(back.log.rate_radps[1][i], log.rate_radps[1][i], 1e-9 * std::abs(log.rate_radps[1][i]));
  }
  EXPECT_TRUE(back.log.position.empty());  // none written, none read
  // With position numbers: written as a column, read back exactly.
  log.position = {0, 0, 1, 1, 2};
  std::ostringstream numbered;
  write_csv_log(numbered, log);
  EXPECT_NE(numbered.str().find(",position\n"), std::string::npos);
  EXPECT_EQ(parse_csv_log("x.csv", numbered.str()).log.position, log.position);
}

TEST(CsvLog, PositionColumnMustHoldPositionNumbers) {
  EXPECT_EQ(error_of("t_s,dial_deg,pitch_deg,roll_deg,gy_dph,position\n0,0,0,0,1,0\n0.1,0,0,0,1,1.5\n"),
            "log.csv:3: position: expected a position number (0, 1, ...), got '1.5'");
  EXPECT_EQ(error_of("t_s,dial_deg,pitch_deg,roll_deg,gy_dph,position\n0,0,0,0,1,-1\n"),
            "log.csv:2: position: expected a position number (0, 1, ...), got '-1'");
}

}  // namespace
}  // namespace nf::app
