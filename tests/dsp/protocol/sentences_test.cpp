// NMEA framing, GPS GGA/RMC, the compass sentence, the output sentences and the host commands.

#include <cmath>
#include <string>
#include <utility>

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
  EXPECT_EQ(field_of("$GPGGA,1*47" + std::string(100, ' ')), "length");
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

TEST(Nmea, AtMostTheMaximumLengthIncludingTheLineEnd) {
  ASSERT_EQ(kNmeaMaxLength, 102u);                              // gpsd 3.22's NMEA_MAX (nmea.hpp says why)
  const std::string body100 = "GPTXT," + std::string(90, 'A');  // "$" + 96 + "*hh" = 100, + CR LF = 102
  EXPECT_TRUE(split_nmea(finish_nmea(body100)));
  const std::string no_crlf = finish_nmea(body100).substr(0, 100);
  EXPECT_TRUE(split_nmea(no_crlf));  // found by the fuzzer: the limit holds with or without CR LF
  EXPECT_TRUE(split_nmea(no_crlf + "\n"));
  EXPECT_TRUE(split_nmea(no_crlf + "\r\r\n"));  // CR CR LF (some receivers): the same sentence
  const std::string body101 = body100 + "A";
  EXPECT_EQ(split_nmea(finish_nmea(body101)).error().field, "length");
  EXPECT_EQ(split_nmea(finish_nmea(body101).substr(0, 101)).error().field, "length");
  EXPECT_EQ(split_nmea(finish_nmea(body101)).error().message, "103 characters with CR LF, expected at most 102");
  // The standard's 82 and everything between is taken.
  for (std::size_t n = 70; n <= 90; ++n) EXPECT_TRUE(split_nmea(finish_nmea("GPTXT," + std::string(n, 'A')))) << n;
}

TEST(Nmea, LowerCaseChecksumDigitsAreAccepted) {
  EXPECT_TRUE(split_nmea("$GPRMC,123519,A,4807.038,N,01131.000,E,022.4,084.4,230394,003.1,W*6a"));
  EXPECT_EQ(split_nmea("$GPRMC,123519,A,4807.038,N,01131.000,E,022.4,084.4,230394,003.1,W*6b").error().field,
            "checksum");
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

TEST(GpsSentence, EachGgaFixQualityHasItsTreatment) {
  // docs/protocols.md "Fix quality": 6 (dead reckoning) and 7 (manual input) are usable latitudes,
  // 8 (simulator) is not a fix.
  const bool usable[10] = {false, true, true, true, true, true, true, true, false, true};
  for (int q = 0; q <= 9; ++q) {
    EXPECT_EQ(fix_quality_usable(q), usable[q]) << q;
    const std::string body =
        "GNGGA,123519.00,4807.03800,N,01131.00000,E," + std::to_string(q) + ",08,0.9,545.4,M,46.9,M,,";
    const Expected<GpsFix> f = decode_gps_sentence(finish_nmea(body));
    ASSERT_TRUE(f) << q << ": " << f.error().message;
    EXPECT_EQ(f->quality, q);
    EXPECT_EQ(f->valid, usable[q]) << q;
    EXPECT_TRUE(f->latitude_rad) << q;  // the position is decoded either way; valid says whether to use it
  }
  EXPECT_FALSE(fix_quality_usable(-1));
  EXPECT_FALSE(fix_quality_usable(10));
  // An empty quality field is no fix.
  const Expected<GpsFix> e =
      decode_gps_sentence(finish_nmea("GPGGA,123519,4807.038,N,01131.000,E,,08,0.9,545.4,M,46.9,M,,"));
  ASSERT_TRUE(e) << e.error().message;
  EXPECT_EQ(e->quality, 0);
  EXPECT_FALSE(e->valid);
}

TEST(GpsSentence, RmcStatusModeAndNavigationalStatus) {
  struct Case {
    const char* tail;  // after the date: magnetic variation, mode, navigational status
    bool valid;
    int quality;
  };
  const char* head = "GNRMC,123519.00,";
  const Case cases[] = {
      {"A|,", true, 1},                          // NMEA 2.0: no mode, status A
      {"V|,", false, 0},    {"A|,,A", true, 1},  // NMEA 2.3
      {"A|,,D", true, 2},   {"A|,,E", true, 6},  // estimated (dead reckoning): usable
      {"A|,,F", true, 5},   {"A|,,M", true, 7},  // manual input: usable
      {"A|,,N", false, 0},                       // not valid, whatever the status says
      {"A|,,P", true, 3},   {"A|,,R", true, 4},
      {"A|,,S", false, 8},                      // simulator: not a fix
      {"V|,,A", false, 0},                      // void, whatever the mode says (u-blox: limits exceeded)
      {"V|,,E", false, 0},  {"A|,,", true, 1},  // an empty mode field
      {"A|,,A,V", true, 1},                     // NMEA 4.1: V = no navigational status given (u-blox sends it always)
      {"A|,,A,S", true, 1}, {"A|,,A,C", true, 1},
      {"A|,,A,U", true, 1}, {"A|,,R,V,extra,9", true, 4},  // fields after the navigational status are ignored
  };
  for (const Case& c : cases) {
    const std::string tail = c.tail;
    const std::string status = tail.substr(0, tail.find('|'));
    const std::string rest = tail.substr(tail.find('|') + 1);
    const std::string body = head + status + ",4807.03800,N,01131.00000,E,0.011,,230394," + rest;
    const Expected<GpsFix> f = decode_gps_sentence(finish_nmea(body));
    ASSERT_TRUE(f) << body << ": " << f.error().field << " " << f.error().message;
    EXPECT_EQ(f->valid, c.valid) << body;
    EXPECT_EQ(f->quality, c.quality) << body;
    EXPECT_NEAR(rad_to_deg(*f->latitude_rad), 48.0 + 7.038 / 60.0, 1e-12) << body;
  }
  const Expected<GpsFix> u =
      decode_gps_sentence(finish_nmea("GNRMC,123519.00,A,4807.03800,N,01131.00000,E,0.011,,230394,,,D,C"));
  ASSERT_TRUE(u);
  EXPECT_EQ(u->mode, 'D');
  EXPECT_EQ(u->navigational_status, 'C');
}

TEST(GpsSentence, EverySimulatedReceiverDecodesToItsSite) {
  ASSERT_EQ(sim::gps_receiver_names().size(), 3u);
  EXPECT_FALSE(sim::gps_receiver_preset("nmea3"));
  for (const std::string& name : sim::gps_receiver_names()) {
    const std::optional<sim::GpsReceiverSpec> r = sim::gps_receiver_preset(name);
    ASSERT_TRUE(r) << name;
    for (double lat : {-39.1234567, 39.1, 89.9999999}) {
      for (int quality : {0, r->fix_quality, r->converging_quality}) {
        const std::string gga = sim::encode_gga(*r, deg_to_rad(lat), deg_to_rad(-116.3), 45296.5, quality, 1234.5678);
        const std::string rmc = sim::encode_rmc(*r, deg_to_rad(lat), deg_to_rad(-116.3), 45296.5, quality);
        for (const std::string& line : {gga, rmc}) {
          EXPECT_LE(line.size(), kNmeaMaxLength) << line;
          const Expected<GpsFix> f = decode_gps_sentence(line);
          ASSERT_TRUE(f) << line << f.error().field << ": " << f.error().message;
          EXPECT_EQ(f->valid, quality != 0) << line;
          EXPECT_EQ(f->quality, quality) << line;
          if (quality == 0 && r->empty_without_fix) {
            EXPECT_FALSE(f->latitude_rad) << line;
            continue;
          }
          ASSERT_TRUE(f->latitude_rad) << line;
          const double lsb_deg = std::pow(10.0, -r->minute_decimals) / 60.0;
          EXPECT_NEAR(rad_to_deg(*f->latitude_rad), lat, 0.5 * lsb_deg + 1e-12) << line;
          EXPECT_NEAR(rad_to_deg(*f->longitude_rad), -116.3, 0.5 * lsb_deg + 1e-12) << line;
        }
      }
    }
  }
  // Today's receiver, byte for byte (checksums computed apart, in Python), and the RTK one over the standard's 82
  // characters.
  EXPECT_EQ(sim::encode_gga(*sim::gps_receiver_preset("nmea2"), deg_to_rad(39.1), deg_to_rad(116.3), 43200.0, 1, 50.0),
            "$GPGGA,120000.00,3906.0000,N,11618.0000,E,1,09,0.9,50.0,M,0.0,M,,*69\r\n");
  const sim::GpsReceiverSpec rtk = *sim::gps_receiver_preset("high_precision");
  const std::string gga = sim::encode_gga(rtk, deg_to_rad(39.1), deg_to_rad(116.3), 43200.0, 4, 50.0);
  EXPECT_EQ(gga, "$GNGGA,120000.00,3906.0000000,N,11618.0000000,E,4,24,0.52,50.000,M,-9.874,M,1.0,0031*41\r\n");
  EXPECT_EQ(gga.size(), 89u);  // over the standard's 82: the decoder held to it took no position from this receiver
  EXPECT_FALSE(rtk.sends_rmc);
  // The lengths docs/simulation.md gives.
  auto lengths = [](const char* name) {
    const sim::GpsReceiverSpec r = *sim::gps_receiver_preset(name);
    return std::make_pair(sim::encode_gga(r, deg_to_rad(39.1), deg_to_rad(116.3), 43200.0, r.fix_quality, 50.0).size(),
                          sim::encode_rmc(r, deg_to_rad(39.1), deg_to_rad(116.3), 43200.0, r.fix_quality).size());
  };
  EXPECT_EQ(lengths("nmea2"), std::make_pair(std::size_t{70}, std::size_t{67}));
  EXPECT_EQ(lengths("nmea41"), std::make_pair(std::size_t{73}, std::size_t{70}));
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
  EXPECT_EQ(field_of("GPGGA,123519,4807.038,N,01131.000,E,1,08,0.9,545.4,M,46.9"), "GGA.fields");
  EXPECT_EQ(field_of("GPGGA,123519,4807.038,N,01131.000,E,1,08,0.9,545.4,M,46.9,M"), "accepted");
  EXPECT_EQ(field_of("GPGGA,123519,4807.038,N,01131.000,E,10,08,0.9,545.4,M,46.9,M,,"), "GGA.quality");
  EXPECT_EQ(field_of("GPRMC,123519,X,4807.038,N,01131.000,E,022.4,084.4,230394,003.1,W"), "RMC.status");
  EXPECT_EQ(field_of("GPRMC,123519,A,4807.038,N,01131.000,E,022.4,084.4"), "RMC.fields");
  EXPECT_EQ(field_of("GPRMC,123519,A,4807.038,N,01131.000,E,022.4,084.4,230394"), "accepted");
  EXPECT_EQ(field_of("GNRMC,123519,A,4807.038,N,01131.000,E,022.4,084.4,230394,,,X,V"), "RMC.mode");
  EXPECT_EQ(field_of("GNRMC,123519,A,4807.038,N,01131.000,E,022.4,084.4,230394,,,A,AV"), "RMC.navigational_status");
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
  EXPECT_LE(format_heading_report({deg_to_rad(359.0), deg_to_rad(99.0), "DONE", 0}).size(), kNmeaSendLength);
}

TEST(OutputSentence, Progress) {
  EXPECT_EQ(format_progress({"DWELL", 1, 2, 42.4}), finish_nmea("PNSKPRG,DWELL,1,2,42,NONE"));
  EXPECT_EQ(format_progress({"TURN", 2, 4, -1.0, "factory"}), finish_nmea("PNSKPRG,TURN,2,4,0,factory"));
  // The longest state and calibration name still make a sentence.
  EXPECT_TRUE(split_nmea(format_progress({"WAIT_POSITION", 36, 36, 99999.0, "0123456789abcdef"})));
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
  // A long reason is cut to fit the standard's 82 characters: what the instrument sends, any reader takes.
  const std::string long_one = format_command_refusal("SEEK.mode", std::string(200, 'r'));
  EXPECT_EQ(long_one.size(), kNmeaSendLength);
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
  c = parse_host_command(finish_nmea("PNSKCAL,unit-7.a_2,41.7125,-60.5"));
  ASSERT_TRUE(c) << c.error().message;
  EXPECT_EQ(c->kind, HostCommandKind::Calibration);
  EXPECT_EQ(c->calibration_id, "unit-7.a_2");
  EXPECT_NEAR(rad_to_deg(c->index_offset_rad), 41.7125, 1e-12);
  EXPECT_DOUBLE_EQ(c->scale_factor_ppm, -60.5);
  EXPECT_EQ(c->sigma_index_offset_rad, 0.0);
  c = parse_host_command(finish_nmea("PNSKCAL,factory,41.7264,113.8,6.4,30.8"));
  ASSERT_TRUE(c) << c.error().message;
  EXPECT_NEAR(rad_to_arcsec(c->sigma_index_offset_rad), 6.4, 1e-9);
  EXPECT_DOUBLE_EQ(c->sigma_scale_factor_ppm, 30.8);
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
  EXPECT_EQ(field_of("PNSKCAL,unit,1"), "PNSKCAL");
  EXPECT_EQ(field_of("PNSKCAL,,1,0"), "PNSKCAL.id");
  EXPECT_EQ(field_of("PNSKCAL,a b,1,0"), "PNSKCAL.id");
  EXPECT_EQ(field_of("PNSKCAL,0123456789abcdefg,1,0"), "PNSKCAL.id");
  EXPECT_EQ(field_of("PNSKCAL,unit,360,0"), "PNSKCAL.index_offset_deg");
  EXPECT_EQ(field_of("PNSKCAL,unit,-1,0"), "PNSKCAL.index_offset_deg");
  EXPECT_EQ(field_of("PNSKCAL,unit,10,5001"), "PNSKCAL.scale_factor_ppm");
  EXPECT_EQ(field_of("PNSKCAL,unit,10,ppm"), "PNSKCAL.scale_factor_ppm");
  EXPECT_EQ(field_of("PNSKCAL,unit,10,5,1"), "PNSKCAL");
  EXPECT_EQ(field_of("PNSKCAL,unit,10,5,-1,2"), "PNSKCAL.sigma_offset_arcsec");
  EXPECT_EQ(field_of("PNSKCAL,unit,10,5,1,x"), "PNSKCAL.sigma_scale_factor_ppm");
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
