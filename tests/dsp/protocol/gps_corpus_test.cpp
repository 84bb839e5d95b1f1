// The GPS decoder on the corpus of real receivers' formats (data/gps_corpus.txt): every entry gives
// what its line says: a usable fix with its latitude and quality, a decoded sentence that is no
// fix, or a refusal naming the field.

#include <algorithm>
#include <array>
#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "dsp/math/units.hpp"
#include "dsp/protocol/gps_sentence.hpp"
#include "dsp/protocol/nmea.hpp"
#include "tests/dsp/protocol/gps_corpus.hpp"

namespace nf::dsp::protocol {
namespace {

using Entry = test::GpsCorpusEntry;

const std::vector<Entry>& corpus() {
  static const std::vector<Entry> entries = test::load_gps_corpus(NF_GPS_CORPUS);
  return entries;
}

TEST(GpsCorpus, EveryEntryDecodesAsItsLineSays) {
  for (const Entry& e : corpus()) {
    SCOPED_TRACE("gps_corpus.txt:" + std::to_string(e.line) + " (" + e.note + "): " + e.sentence);
    const Expected<GpsFix> fix = decode_gps_sentence(e.sentence);
    // Every entry is checked, a failing one does not hide the next (no ASSERT in the loop).
    if (e.kind == Entry::Kind::kRefused) {
      if (fix) {
        ADD_FAILURE() << "accepted";
        continue;
      }
      EXPECT_EQ(fix.error().field, e.refused_field) << fix.error().message;
      EXPECT_FALSE(fix.error().message.empty());
      continue;
    }
    if (!fix) {
      ADD_FAILURE() << "refused: " << fix.error().field << ": " << fix.error().message;
      continue;
    }
    EXPECT_EQ(fix->valid, e.kind == Entry::Kind::kValid);
    EXPECT_EQ(fix->quality, e.quality);
    EXPECT_EQ(fix->latitude_rad.has_value(), e.latitude_deg.has_value());
    if (e.latitude_deg && fix->latitude_rad) {
      EXPECT_NEAR(rad_to_deg(*fix->latitude_rad), *e.latitude_deg, 1e-9);
    }
    if (e.kind == Entry::Kind::kValid) {
      EXPECT_TRUE(fix->longitude_rad);
    }
  }
}

TEST(GpsCorpus, CoversWhatTheDecoderMustTake) {
  std::array<int, 10> quality{};  // entries decoded with each quality
  int valid = 0, nofix = 0, refused = 0, over_82 = 0, longest = 0;
  bool refused_by[4] = {};  // length, checksum, address, a field
  for (const Entry& e : corpus()) {
    const auto n = static_cast<int>(e.sentence.size()) + 2;  // with CR LF
    if (e.kind != Entry::Kind::kRefused) {
      ++quality.at(static_cast<std::size_t>(e.quality));
      (e.kind == Entry::Kind::kValid ? valid : nofix) += 1;
      if (n > static_cast<int>(kNmeaSendLength)) ++over_82;
      longest = std::max(longest, n);
    } else {
      ++refused;
      refused_by[0] |= e.refused_field == "length";
      refused_by[1] |= e.refused_field == "checksum";
      refused_by[2] |= e.refused_field == "address";
      refused_by[3] |= e.refused_field.find('.') != std::string::npos;
    }
  }
  EXPECT_EQ(valid + nofix + refused, 74);  // the whole file was read
  EXPECT_EQ(valid, 46);
  EXPECT_EQ(nofix, 10);
  EXPECT_EQ(refused, 18);
  for (int q = 0; q <= 9; ++q) EXPECT_GT(quality[static_cast<std::size_t>(q)], 0) << "no entry of quality " << q;
  EXPECT_GE(over_82, 6);  // high-precision and RTK sentences
  EXPECT_EQ(longest, static_cast<int>(kNmeaMaxLength));
  for (bool b : refused_by) EXPECT_TRUE(b);
}

}  // namespace
}  // namespace nf::dsp::protocol
