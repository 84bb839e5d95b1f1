// The simulated host (sim/host_session): the heading sentence it keeps is the one after the last
// $PNSKHDG, whatever its talker; it asks for its talker before anything else; a line cut by a
// read is a line still coming.

#include "sim/host_session.hpp"

#include <gtest/gtest.h>

#include <string>

#include "dsp/protocol/nmea.hpp"

namespace nf::sim {
namespace {

std::string line(const std::string& body) { return dsp::protocol::finish_nmea(body); }

// A fault before the seek (the home or the BIT failed): the host seeks once the fault's heading
// report is in, not at the progress sentence just before it, so that report is not taken for the
// answer.
TEST(HostSession, SeeksAfterAFaultsHeadingReportAndWaitsForTheRetrysAnswer) {
  HostSession h({});
  h.feed(line("PNSKPRG,HOMING,0,0,0,factory"), 0.1);
  EXPECT_FALSE(h.pending(0.2));
  h.feed(line("PNSKPRG,FAULT,0,0,0,factory"), 1.0);
  EXPECT_FALSE(h.pending(1.0));  // the report is still coming
  h.feed(line("PNSKHDG,,,FAULT,16") + line("HEHDT,,T"), 1.002);
  ASSERT_TRUE(h.pending(1.003));  // now the seek
  EXPECT_FALSE(h.finished());     // the report came before it
  h.feed(line("PNSKPRG,HOMING,0,0,0,factory"), 1.01);
  h.feed(line("PNSKHDG,,,FAULT,16") + line("HEHDT,,T"), 2.1);
  EXPECT_TRUE(h.finished());  // the retry's answer
}

TEST(HostSession, KeepsTheHeadingSentenceAfterTheLastReport) {
  HostSession h({});
  h.feed(line("PNSKPRG,READY,0,0,0"), 0.1);
  ASSERT_TRUE(h.pending(0.6));  // the seek
  EXPECT_FALSE(h.hdt_after_heading());
  h.feed(line("PNSKHDG,,,READY,0") + line("HEHDT,,T"), 1.0);
  ASSERT_TRUE(h.hdt_after_heading());
  EXPECT_FALSE(h.hdt_after_heading()->heading_deg);
  EXPECT_FALSE(h.finished());
  // The answer: until its own HDT comes, there is none (the READY one is not its).
  const std::string hdg = line("PNSKHDG,123.4568,0.0100,DONE,0");
  h.feed(hdg, 2.0);
  EXPECT_TRUE(h.finished());
  EXPECT_FALSE(h.hdt_after_heading());
  const std::string hdt = line("HCHDT,123.4568,T");
  h.feed(hdt.substr(0, 10), 2.001);
  EXPECT_TRUE(h.mid_line());
  EXPECT_FALSE(h.hdt_after_heading());
  h.feed(hdt.substr(10), 2.002);
  EXPECT_FALSE(h.mid_line());
  ASSERT_TRUE(h.hdt_after_heading());
  EXPECT_EQ(h.hdt_after_heading()->talker, "HC");
  EXPECT_DOUBLE_EQ(*h.hdt_after_heading()->heading_deg, 123.4568);
  EXPECT_EQ(h.hdt_after_heading()->sentence + "\r\n", hdt);
  EXPECT_DOUBLE_EQ(h.hdt_after_heading()->received_s, 2.002);
  // Progress after it changes nothing.
  h.feed(line("PNSKPRG,DONE,2,2,0"), 3.0);
  EXPECT_EQ(h.hdt_after_heading()->talker, "HC");
}

TEST(HostSession, AsksForItsTalkerFirst) {
  HostSessionConfig c;
  c.heading_talker = "GP";
  c.send_talker = true;
  c.send_position = true;
  c.latitude_deg = 39.1;
  c.longitude_deg = 116.3;
  HostSession h(c);
  h.feed(line("PNSKPRG,WAIT_POSITION,0,0,0"), 0.1);
  EXPECT_FALSE(h.pending(0.2));  // nothing before position_at_s
  EXPECT_EQ(h.pending(0.5), line("PNSKCMD,TALKER,GP"));
  EXPECT_EQ(h.pending(0.5), line("PNSKCMD,POS,39.100000,N,116.300000,E"));
  EXPECT_EQ(h.pending(0.5), line("PNSKCMD,SEEK,2POS"));
  EXPECT_FALSE(h.pending(0.5));
}

}  // namespace
}  // namespace nf::sim
