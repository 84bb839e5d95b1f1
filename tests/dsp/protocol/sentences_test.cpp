// NMEA framing, GPS GGA/RMC, the compass sentence, the output sentences and the host commands.

#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "dsp/math/units.hpp"
#include "dsp/protocol/compass_sentence.hpp"
#include "dsp/protocol/gps_sentence.hpp"
#include "dsp/protocol/host_command.hpp"
#include "dsp/protocol/nmea.hpp"
#include "dsp/protocol/output_sentence.hpp"
#include "sim/sensor_frames.hpp"

namespace nf::dsp::protocol {
namespace {

// The textbook sentences (NMEA 0183 reference examples).
const char* kGga = "$GPGGA,123519,4807.038,N,01131.000,E,1,08,0.9,545.4,M,46.9,M,,*47\r\n";
const char* kRmc = "$GPRMC,123519,A,4807.038,N,01131.000,E,022.4,084.4,230394,003.1,W*6A\r\n";

TEST(Nmea, SplitsAValidSentence) {
  const Expected<NmeaSentence> s = split_nmea(kGga);
  ASSERT_TRUE(s) << s.error().message;
  EXPECT_EQ(s->address, "GPGGA");
  ASSERT_EQ(s->fields.size(), 14u);
  EXPECT_EQ(s->fields[0], "123519");
  EXPECT_EQ(s->fields[13], "");
  EXPECT_TRUE(split_nmea("$GPGGA,123519,4807.038,N,01131.000,E,1,08,0.9,545.4,M,46.9,M,,*47"));  // no CR LF
}

TEST(Nmea, RefusesEachKindOfDamageByName) {
  const std::string good = kGga;
  auto field_of = [](const std::string& line) {
    const Expected<NmeaSentence> s = split_nmea(line);
    return s ? std::string("accepted") : s.error().field;
  };
  EXPECT_EQ(field_of(good.substr(1)), "start");
  EXPECT_EQ(field_of("$GPGGA,1*47" + std::string(80, ' ')), "length");
  std::string wrong = good;
  wrong[10] = '9';
  EXPECT_EQ(field_of(wrong), "checksum");
  EXPECT_EQ(field_of("$GPGGA,123519*4"), "checksum");
  EXPECT_EQ(field_of("$GPGGA,123519*G7"), "checksum");
  EXPECT_EQ(field_of("$GPGGA,123519"), "checksum");
  EXPECT_EQ(field_of(std::string("$GPGGA,12\x01") + "3*00"), "character");
  EXPECT_EQ(field_of(finish_nmea("gpgga,1")), "address");
  EXPECT_EQ(field_of(finish_nmea("G,1")), "address");
}

TEST(Nmea, EightyTwoCharactersIncludingTheLineEnd) {
  const std::string body80 = "GPTXT," + std::string(70, 'A');  // "$" + 76 + "*hh" = 80, + CR LF = 82
  EXPECT_TRUE(split_nmea(finish_nmea(body80)));
  const std::string no_crlf = finish_nmea(body80).substr(0, 80);
  EXPECT_TRUE(split_nmea(no_crlf));  // found by the fuzzer: the limit holds with or without CR LF
  const std::string body81 = body80 + "A";
  EXPECT_EQ(split_nmea(finish_nmea(body81)).error().field, "length");
  EXPECT_EQ(split_nmea(finish_nmea(body81).substr(0, 81)).error().field, "length");
}

TEST(Nmea, LowerCaseChecksumDigitsAreAccepted) {
  EXPECT_TRUE(split_nmea("$GPRMC,123519,A,4807.038,N,01131.000,E,022.4,084.4,230394,003.1,W*6a"));
}

TEST(GpsSentence, GgaTextbookValues) {
  const Expected<GpsFix> f = decode_gps_sentence(kGga);
  ASSERT_TRUE(f) << f.error().field << ": " << f.error().message;
  EXPECT_TRUE(f->valid);
  EXPECT_NEAR(rad_to_deg(*f->latitude_rad), 48.0 + 7.038 / 60.0, 1e-12);
  EXPECT_NEAR(rad_to_deg(*f->longitude_rad), 11.0 + 31.0 / 60.0, 1e-12);
  EXPECT_EQ(f->quality, 1);
  EXPECT_EQ(*f->satellites, 8);
  EXPECT_DOUBLE_EQ(*f->hdop, 0.9);
  EXPECT_DOUBLE_EQ(*f->altitude_m, 545.4);
  EXPECT_DOUBLE_EQ(*f->utc_s, 12 * 3600 + 35 * 60 + 19);
}

TEST(GpsSentence, RmcTextbookValues) {
  const Expected<GpsFix> f = decode_gps_sentence(kRmc);
  ASSERT_TRUE(f) << f.error().field << ": " << f.error().message;
  EXPECT_TRUE(f->valid);
  EXPECT_NEAR(rad_to_deg(*f->latitude_rad), 48.0 + 7.038 / 60.0, 1e-12);
}

TEST(GpsSentence, NoFixDecodesAsInvalidWithoutAPosition) {
  const Expected<GpsFix> f = decode_gps_sentence("$GPGGA,,,,,,0,00,99.99,,,,,,*48");
  ASSERT_TRUE(f) << f.error().message;
  EXPECT_FALSE(f->valid);
  EXPECT_FALSE(f->latitude_rad);
  const Expected<GpsFix> r = decode_gps_sentence(sim::encode_rmc(0.5, 2.0, 100.0, false));
  ASSERT_TRUE(r);
  EXPECT_FALSE(r->valid);
}

TEST(GpsSentence, SouthAndWestAreNegativeAndSimRoundTrips) {
  for (double lat : {-39.1, 0.0, 39.1, 89.99}) {
    for (double lon : {-179.5, -0.01, 116.3}) {
      const Expected<GpsFix> g = decode_gps_sentence(sim::encode_gga(deg_to_rad(lat), deg_to_rad(lon), 45296.5));
      ASSERT_TRUE(g) << g.error().field << ": " << g.error().message;
      EXPECT_NEAR(rad_to_deg(*g->latitude_rad), lat, 1e-6);  // 0.0001 minute
      EXPECT_NEAR(rad_to_deg(*g->longitude_rad), lon, 1e-6);
      EXPECT_NEAR(*g->utc_s, 45296.5, 1e-9);
      const Expected<GpsFix> r = decode_gps_sentence(sim::encode_rmc(deg_to_rad(lat), deg_to_rad(lon), 45296.5));
      ASSERT_TRUE(r) << r.error().field << ": " << r.error().message;
      EXPECT_NEAR(rad_to_deg(*r->latitude_rad), lat, 1e-6);
    }
  }
}

TEST(GpsSentence, RefusesMalformedFieldsByName) {
  auto field_of = [](const std::string& body) {
    const Expected<GpsFix> f = decode_gps_sentence(finish_nmea(body));
    return f ? std::string("accepted") : f.error().field;
  };
  EXPECT_EQ(field_of("GPGGA,123519,4860.000,N,01131.000,E,1,08,0.9,545.4,M,46.9,M,,"), "GGA.latitude");
  EXPECT_EQ(field_of("GPGGA,123519,9100.000,N,01131.000,E,1,08,0.9,545.4,M,46.9,M,,"), "GGA.latitude");
  EXPECT_EQ(field_of("GPGGA,123519,4807.038,X,01131.000,E,1,08,0.9,545.4,M,46.9,M,,"), "GGA.latitude_hemisphere");
  EXPECT_EQ(field_of("GPGGA,123519,4807.038,N,18131.000,E,1,08,0.9,545.4,M,46.9,M,,"), "GGA.longitude");
  EXPECT_EQ(field_of("GPGGA,253519,4807.038,N,01131.000,E,1,08,0.9,545.4,M,46.9,M,,"), "GGA.time");
  EXPECT_EQ(field_of("GPGGA,123519,4807.038,N,01131.000,E,Q,08,0.9,545.4,M,46.9,M,,"), "GGA.quality");
  EXPECT_EQ(field_of("GPGGA,123519,4807.038,N,01131.000,E,1,08,0.9,545.4,M,46.9,M"), "GGA.fields");
  EXPECT_EQ(field_of("GPRMC,123519,X,4807.038,N,01131.000,E,022.4,084.4,230394,003.1,W"), "RMC.status");
  EXPECT_EQ(field_of("GPRMC,123519,A,4807.038,N,01131.000,E"), "RMC.fields");
  EXPECT_EQ(field_of("GPGSV,1,1,00"), "address");
  EXPECT_EQ(field_of("GPGGA,123519,48x7.038,N,01131.000,E,1,08,0.9,545.4,M,46.9,M,,"), "GGA.latitude");
  EXPECT_EQ(field_of("GPGGA,123519,1e3,N,01131.000,E,1,08,0.9,545.4,M,46.9,M,,"), "GGA.latitude");
}

TEST(CompassSentence, DecodesAndRoundTrips) {
  const Expected<CompassReading> c = decode_compass_sentence("123.4,-03.0,004.0\r\n");
  ASSERT_TRUE(c) << c.error().message;
  EXPECT_NEAR(rad_to_deg(c->heading_rad), 123.4, 1e-12);
  EXPECT_NEAR(rad_to_deg(c->roll_rad), -3.0, 1e-12);
  EXPECT_NEAR(rad_to_deg(c->pitch_rad), 4.0, 1e-12);
  for (double h : {0.0, 0.04, 45.0, 359.94, 359.96}) {
    const Expected<CompassReading> r = decode_compass_sentence(sim::encode_compass_sentence(deg_to_rad(h), 0.1, -0.1));
    ASSERT_TRUE(r) << h << ": " << r.error().message;
    EXPECT_NEAR(rad_to_deg(wrap_pi(r->heading_rad - deg_to_rad(h))), 0.0, 0.05 + 1e-9);
  }
}

TEST(CompassSentence, RefusesMalformedInputByName) {
  auto field_of = [](const std::string& line) {
    const Expected<CompassReading> c = decode_compass_sentence(line);
    return c ? std::string("accepted") : c.error().field;
  };
  EXPECT_EQ(field_of("360.0,0.0,0.0\r\n"), "heading");
  EXPECT_EQ(field_of("-1.0,0.0,0.0"), "heading");
  EXPECT_EQ(field_of("10.0,181.0,0.0"), "roll");
  EXPECT_EQ(field_of("10.0,0.0,abc"), "pitch");
  EXPECT_EQ(field_of("10.0,0.0"), "fields");
  EXPECT_EQ(field_of("10.0,0.0,1.0,2.0"), "fields");
  EXPECT_EQ(field_of(""), "fields");
  EXPECT_EQ(field_of("10.0,,1.0"), "roll");
  EXPECT_EQ(field_of(std::string(50, '1')), "length");
}

TEST(OutputSentence, HdtCarriesTheHeadingOrNothing) {
  EXPECT_EQ(format_hdt(deg_to_rad(123.45678)), finish_nmea("HEHDT,123.4568,T"));
  EXPECT_EQ(format_hdt(deg_to_rad(359.99996)), finish_nmea("HEHDT,0.0000,T"));
  EXPECT_EQ(format_hdt(deg_to_rad(-0.5)), finish_nmea("HEHDT,359.5000,T"));
  EXPECT_EQ(format_hdt(std::nullopt), finish_nmea("HEHDT,,T"));
  EXPECT_EQ(format_hdt(std::nan("")), finish_nmea("HEHDT,,T"));
  const std::string line = format_hdt(1.0);  // split_nmea returns views into the line
  const Expected<NmeaSentence> s = split_nmea(line);
  ASSERT_TRUE(s);
  EXPECT_EQ(s->address, "HEHDT");
}

TEST(OutputSentence, HdtTalkerIsSelectable) {
  EXPECT_EQ(format_hdt(deg_to_rad(45.0), "HC"), finish_nmea("HCHDT,45.0000,T"));
  EXPECT_EQ(format_hdt(std::nullopt, "GP"), finish_nmea("GPHDT,,T"));
  // Not a talker: the sentence stays a well-formed $HEHDT.
  for (const char* bad : {"", "H", "hc", "HCX", "PN", "H1", "  "})
    EXPECT_EQ(format_hdt(deg_to_rad(45.0), bad), finish_nmea("HEHDT,45.0000,T")) << "'" << bad << "'";
  EXPECT_TRUE(is_heading_talker("HE"));
  EXPECT_TRUE(is_heading_talker("IN"));
  EXPECT_TRUE(is_heading_talker("ZZ"));
  EXPECT_FALSE(is_heading_talker("PX"));  // $PXHDT would be a proprietary sentence of maker XHD
  EXPECT_FALSE(is_heading_talker("He"));
  EXPECT_FALSE(is_heading_talker("U1"));
}

TEST(OutputSentence, HeadingReportNeverCarriesAHeadingWithoutItsSigma) {
  HeadingReport r{deg_to_rad(30.0), deg_to_rad(0.0125), "DONE", 0};
  EXPECT_EQ(format_heading_report(r), finish_nmea("PNSKHDG,30.0000,0.0125,DONE,0"));
  r.sigma_rad.reset();
  EXPECT_EQ(format_heading_report(r), finish_nmea("PNSKHDG,,,DONE,0"));
  EXPECT_EQ(format_heading_report({std::nullopt, std::nullopt, "FAULT", 7}), finish_nmea("PNSKHDG,,,FAULT,7"));
  EXPECT_LE(format_heading_report({deg_to_rad(359.0), deg_to_rad(99.0), "DONE", 0}).size(), kNmeaMaxLength);
}

TEST(OutputSentence, Progress) {
  EXPECT_EQ(format_progress({"DWELL", 1, 2, 42.4}), finish_nmea("PNSKPRG,DWELL,1,2,42"));
  EXPECT_EQ(format_progress({"TURN", 2, 4, -1.0}), finish_nmea("PNSKPRG,TURN,2,4,0"));
}

TEST(OutputSentence, CommandRefusalNamesTheFieldAndStaysASentence) {
  EXPECT_EQ(format_command_refusal("SEEK.dwell_s", "expected 1 to 3600 s"),
            finish_nmea("PNSKNAK,SEEK.dwell_s,expected 1 to 3600 s"));
  // Delimiters and reserved characters in the text cannot break the sentence.
  const std::string odd = format_command_refusal("a,b", "x*y$z,w\r\n");
  const Expected<NmeaSentence> s = split_nmea(odd);
  ASSERT_TRUE(s) << s.error().message;
  EXPECT_EQ(s->address, "PNSKNAK");
  ASSERT_EQ(s->fields.size(), 2u);
  EXPECT_EQ(s->fields[0], "a;b");
  EXPECT_EQ(s->fields[1], "x y z;w  ");
  // A long reason is cut to fit 82 characters.
  const std::string long_one = format_command_refusal("SEEK.mode", std::string(200, 'r'));
  EXPECT_EQ(long_one.size(), kNmeaMaxLength);
  EXPECT_TRUE(split_nmea(long_one));
}

TEST(HostCommand, ParsesEachCommand) {
  Expected<HostCommand> c = parse_host_command(finish_nmea("PNSKCMD,SEEK,2POS"));
  ASSERT_TRUE(c) << c.error().message;
  EXPECT_EQ(c->kind, HostCommandKind::Seek);
  EXPECT_EQ(c->mode, SeekMode::TwoPosition);
  EXPECT_FALSE(c->dwell_s);
  c = parse_host_command(finish_nmea("PNSKCMD,SEEK,4POS,120"));
  ASSERT_TRUE(c) << c.error().message;
  EXPECT_EQ(c->positions, 4);
  EXPECT_DOUBLE_EQ(*c->dwell_s, 120.0);
  c = parse_host_command(finish_nmea("PNSKCMD,SEEK,NPOS,8,30"));
  ASSERT_TRUE(c) << c.error().message;
  EXPECT_EQ(c->mode, SeekMode::NPosition);
  EXPECT_EQ(c->positions, 8);
  EXPECT_DOUBLE_EQ(*c->dwell_s, 30.0);
  c = parse_host_command(finish_nmea("PNSKCMD,POS,39.1000,N,116.3000,W"));
  ASSERT_TRUE(c) << c.error().message;
  EXPECT_EQ(c->kind, HostCommandKind::Position);
  EXPECT_NEAR(rad_to_deg(c->latitude_rad), 39.1, 1e-12);
  EXPECT_NEAR(rad_to_deg(c->longitude_rad), -116.3, 1e-12);
  c = parse_host_command(finish_nmea("PNSKCMD,ABORT"));
  ASSERT_TRUE(c);
  EXPECT_EQ(c->kind, HostCommandKind::Abort);
  c = parse_host_command(finish_nmea("PNSKCMD,STATUS"));
  ASSERT_TRUE(c);
  EXPECT_EQ(c->kind, HostCommandKind::Status);
  c = parse_host_command(finish_nmea("PNSKCMD,TALKER,HC"));
  ASSERT_TRUE(c) << c.error().message;
  EXPECT_EQ(c->kind, HostCommandKind::Talker);
  EXPECT_EQ(c->talker, "HC");
}

TEST(HostCommand, RefusesBadCommandsByName) {
  auto field_of = [](const std::string& body) {
    const Expected<HostCommand> c = parse_host_command(finish_nmea(body));
    return c ? std::string("accepted") : c.error().field;
  };
  EXPECT_EQ(field_of("PNSKCMD,FLY"), "command");
  EXPECT_EQ(field_of("PNSKCMD"), "command");
  EXPECT_EQ(field_of("PNSKXXX,SEEK,2POS"), "address");
  EXPECT_EQ(field_of("PNSKCMD,SEEK"), "SEEK");
  EXPECT_EQ(field_of("PNSKCMD,SEEK,3POS"), "SEEK.mode");
  EXPECT_EQ(field_of("PNSKCMD,SEEK,2POS,0.5"), "SEEK.dwell_s");
  EXPECT_EQ(field_of("PNSKCMD,SEEK,2POS,60,1"), "SEEK");
  EXPECT_EQ(field_of("PNSKCMD,SEEK,NPOS"), "SEEK");
  EXPECT_EQ(field_of("PNSKCMD,SEEK,NPOS,2"), "SEEK.positions");
  EXPECT_EQ(field_of("PNSKCMD,SEEK,NPOS,37"), "SEEK.positions");
  EXPECT_EQ(field_of("PNSKCMD,POS,91,N,1,E"), "POS.latitude");
  EXPECT_EQ(field_of("PNSKCMD,POS,39,Q,1,E"), "POS.latitude_hemisphere");
  EXPECT_EQ(field_of("PNSKCMD,POS,39,N,1"), "POS");
  EXPECT_EQ(field_of("PNSKCMD,ABORT,NOW"), "ABORT");
  EXPECT_EQ(field_of("PNSKCMD,TALKER"), "TALKER");
  EXPECT_EQ(field_of("PNSKCMD,TALKER,HC,GP"), "TALKER");
  EXPECT_EQ(field_of("PNSKCMD,TALKER,hc"), "TALKER.talker");
  EXPECT_EQ(field_of("PNSKCMD,TALKER,HCX"), "TALKER.talker");
  EXPECT_EQ(field_of("PNSKCMD,TALKER,PN"), "TALKER.talker");
  EXPECT_EQ(field_of("PNSKCMD,TALKER,"), "TALKER.talker");
  EXPECT_FALSE(parse_host_command("$PNSKCMD,ABORT*00"));
}

}  // namespace
}  // namespace nf::dsp::protocol
