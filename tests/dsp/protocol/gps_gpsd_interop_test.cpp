// gpsd as an oracle for the GPS decoder (label `interop`): every corpus line that the decoder takes
// as a usable fix is fed to gpsd 3.22 (`gpsfake -1 -q -p LOG`, Debian packages gpsd and
// gpsd-clients, installed by scripts/bootstrap), and gpsd's TPV latitude must equal ours. Where
// gpsd 3.22 differs (gpsd=none in the corpus: a talker it does not know, GQ or GI; a GGA with 0
// satellites, which it takes for no fix, dead reckoning and manual input included) it must give no
// latitude, so that the difference is known and docs/protocols.md stays true.
// gpsfake needs about 2 s per log, mostly waiting: the logs run 8 at a time, each gpsd on a port
// of its own (gpsfake's own choice of a free port races between instances started together: a
// clash lost one in about a hundred runs). gpsfake itself races its gpsd: it connects to the TCP
// port once the daemon's control socket exists, which gpsd creates before it listens; under load
// "socket error [Errno 111] Connection refused" ends about one run in twenty (17 of 320 with the
// two cores busy; a single solo retry still lost a log in about one CI run in ten). So a log that
// got no answer from gpsd is run again alone, kAttempts runs in all, and one that got an answer
// but no latitude once more; each gpsfake gets a TMPDIR of its own, so that a control socket left
// by a killed gpsfake of a reused pid is never taken for a fresh one.

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "dsp/math/units.hpp"
#include "dsp/protocol/gps_sentence.hpp"
#include "tests/dsp/protocol/gps_corpus.hpp"

namespace nf::dsp::protocol {
namespace {

using Entry = test::GpsCorpusEntry;

constexpr std::size_t kAtOnce = 8;
constexpr int kAttempts = 6;

struct GpsdRun {
  std::string log;
  FILE* pipe = nullptr;
  std::string output;
};

// A port per log, away from gpsd's 2947 and from another process's run of this test.
int port(std::size_t i) {
  return 20000 + static_cast<int>((static_cast<unsigned>(::getpid()) % 900u) * 16u) + static_cast<int>(i % kAtOnce);
}

// gpsfake's control socket goes to $TMPDIR; the log's own directory (made by gpsd_latitudes) is
// one that no other gpsfake uses at the same time.
FILE* start_gpsfake(const std::string& log, int port) {
  // gpsd is in /usr/sbin, which a user's PATH may lack. gpsfake takes about 2 s; one that hangs
  // (seen under load: its gpsd gone, gpsfake deaf to SIGTERM) is killed 5 s after the TERM.
  const std::string tmpdir = std::filesystem::path(log).replace_extension(".d").string();
  std::filesystem::create_directories(tmpdir);
  const std::string cmd = "PATH=\"$PATH:/usr/sbin:/sbin\" TMPDIR='" + tmpdir + "' timeout -k 5 30 gpsfake -1 -q -P " +
                          std::to_string(port) + " -p '" + log + "' 2>&1";
  return ::popen(cmd.c_str(), "r");
}

std::string finish(FILE* pipe) {
  std::string out;
  if (pipe == nullptr) return out;
  char buf[4096];
  while (std::fgets(buf, sizeof buf, pipe) != nullptr) out += buf;
  ::pclose(pipe);
  return out;
}

// The last TPV latitude in gpsd's output, or nothing.
std::optional<double> last_latitude(const std::string& output) {
  std::optional<double> lat;
  for (std::size_t at = 0; (at = output.find("{\"class\":\"TPV\"", at)) != std::string::npos; ++at) {
    const std::size_t end = output.find('\n', at);
    const std::string tpv = output.substr(at, end == std::string::npos ? std::string::npos : end - at);
    const std::size_t l = tpv.find("\"lat\":");
    if (l != std::string::npos) lat = std::strtod(tpv.c_str() + l + 6, nullptr);
  }
  return lat;
}

// An answer is gpsd's report, or gpsfake's refusal of a log in which gpsd's own packet lexer
// (gpsfake runs it before it starts gpsd) finds no sentence: a talker gpsd does not know.
bool gpsd_answered(const std::string& output) {
  return output.find("{\"class\":\"VERSION\"") != std::string::npos ||
         output.find("gpsfake: zero-length packet from") != std::string::npos;
}

struct GpsdAnswer {
  std::optional<double> latitude;
  std::string output;  // gpsfake's and gpsd's last output, for a failure message
};

// For each sentence, the last TPV latitude gpsd reports for a log holding it alone, or nothing.
std::vector<GpsdAnswer> gpsd_latitudes(const std::vector<std::string>& sentences) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("nf_gpsd_interop_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  std::vector<GpsdAnswer> lat(sentences.size());
  for (std::size_t first = 0; first < sentences.size(); first += kAtOnce) {
    std::vector<GpsdRun> runs;
    for (std::size_t i = first; i < std::min(sentences.size(), first + kAtOnce); ++i) {
      GpsdRun r;
      r.log = (dir / ("line" + std::to_string(i) + ".log")).string();
      std::ofstream(r.log) << sentences[i] << "\r\n";
      r.pipe = start_gpsfake(r.log, port(i));
      runs.push_back(r);
    }
    for (std::size_t k = 0; k < runs.size(); ++k) {
      GpsdRun& r = runs[k];
      r.output = finish(r.pipe);
      // gpsd never answered (the race above): again, alone, a few times.
      for (int attempt = 1; attempt < kAttempts && !gpsd_answered(r.output); ++attempt) {
        std::printf("%s: no answer from gpsd at attempt %d, again\n", r.log.c_str(), attempt);
        r.output = finish(start_gpsfake(r.log, port(first + k)));
      }
      // An answer without a latitude (under load gpsfake can end before gpsd's report): once more.
      // A sentence gpsd really gives no latitude for stays without one.
      if (gpsd_answered(r.output) && !last_latitude(r.output)) {
        const std::string again = finish(start_gpsfake(r.log, port(first + k)));
        if (gpsd_answered(again)) r.output = again;
      }
      lat[first + k] = {last_latitude(r.output), r.output};
    }
  }
  std::filesystem::remove_all(dir);
  return lat;
}

bool gpsfake_installed() {
  return std::system("PATH=\"$PATH:/usr/sbin:/sbin\"; command -v gpsfake >/dev/null && command -v gpsd >/dev/null") ==
         0;
}

TEST(GpsdInterop, EveryUsableCorpusLatitudeIsGpsds) {
  ASSERT_TRUE(gpsfake_installed()) << "gpsfake and gpsd are missing: scripts/bootstrap installs gpsd and gpsd-clients";
  std::vector<Entry> entries;
  std::vector<std::string> sentences;
  for (const Entry& e : test::load_gps_corpus(NF_GPS_CORPUS))
    if (e.kind == Entry::Kind::kValid && e.gpsd_reads) {
      entries.push_back(e);
      sentences.push_back(e.sentence);
    }
  ASSERT_EQ(entries.size(), 41u);
  const std::vector<GpsdAnswer> gpsd = gpsd_latitudes(sentences);
  int compared = 0;
  for (std::size_t i = 0; i < entries.size(); ++i) {
    SCOPED_TRACE("gps_corpus.txt:" + std::to_string(entries[i].line) + " (" + entries[i].note + "): " + sentences[i]);
    const Expected<GpsFix> ours = decode_gps_sentence(sentences[i]);
    if (!ours || !ours->valid || !ours->latitude_rad) {
      ADD_FAILURE() << "not a usable fix for the decoder";
      continue;
    }
    if (!gpsd[i].latitude) {
      ADD_FAILURE() << "gpsd reported no latitude; gpsfake printed:\n" << gpsd[i].output;
      continue;
    }
    // gpsd prints 9 decimals of a degree.
    EXPECT_NEAR(rad_to_deg(*ours->latitude_rad), *gpsd[i].latitude, 1e-9);
    ++compared;
  }
  EXPECT_EQ(compared, 41);
}

TEST(GpsdInterop, GpsdGivesNoLatitudeWhereTheCorpusSaysItDiffers) {
  ASSERT_TRUE(gpsfake_installed()) << "gpsfake and gpsd are missing: scripts/bootstrap installs gpsd and gpsd-clients";
  std::vector<std::string> differs, too_long;
  for (const Entry& e : test::load_gps_corpus(NF_GPS_CORPUS)) {
    if (!e.gpsd_reads) differs.push_back(e.sentence);
    if (e.kind == Entry::Kind::kRefused && e.refused_field == "length") too_long.push_back(e.sentence);
  }
  ASSERT_EQ(differs.size(), 5u);   // GQ (QZSS), GI (NavIC); quality 6 twice and 7 with 0 satellites
  ASSERT_EQ(too_long.size(), 1u);  // 103 characters: over gpsd's NMEA_MAX as over ours
  std::vector<std::string> all = differs;
  all.insert(all.end(), too_long.begin(), too_long.end());
  const std::vector<GpsdAnswer> gpsd = gpsd_latitudes(all);
  for (std::size_t i = 0; i < all.size(); ++i) {
    // No latitude must be gpsd's answer, not gpsfake's failure to start it.
    EXPECT_TRUE(gpsd_answered(gpsd[i].output)) << all[i] << ": gpsd never answered; gpsfake printed:\n"
                                               << gpsd[i].output;
    EXPECT_FALSE(gpsd[i].latitude) << all[i] << ": gpsd reads it now; correct its corpus line";
    const Expected<GpsFix> ours = decode_gps_sentence(all[i]);
    // For the instrument a usable fix all the same, but the one too long.
    EXPECT_EQ(ours && ours->valid, i < differs.size()) << all[i];
  }
}

}  // namespace
}  // namespace nf::dsp::protocol
