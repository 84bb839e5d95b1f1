#pragma once
// The GPS sentence corpus (tests/dsp/protocol/data/gps_corpus.txt, its header says the format):
// sentences as real receivers send them, each with what the decoder must give. Read by the corpus
// test and by the gpsd interop test.

#include <fstream>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace nf::test {

struct GpsCorpusEntry {
  enum class Kind { kValid, kNoFix, kRefused };
  int line = 0;  // in the file, for messages
  std::string sentence;
  Kind kind = Kind::kValid;
  int quality = 0;                     // kValid, kNoFix
  std::optional<double> latitude_deg;  // kValid (always), kNoFix (when the sentence has one)
  std::string refused_field;           // kRefused
  bool gpsd_reads = true;              // false: gpsd 3.22 reports no latitude for it
  std::string note;
};

inline std::vector<GpsCorpusEntry> load_gps_corpus(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open");
  std::vector<GpsCorpusEntry> entries;
  std::string text;
  for (int n = 1; std::getline(in, text); ++n) {
    if (text.empty() || text[0] == '#') continue;
    auto fail = [&](const std::string& why) { throw std::runtime_error(path + ":" + std::to_string(n) + ": " + why); };
    GpsCorpusEntry e;
    e.line = n;
    const std::size_t hash = text.find(" # ");
    if (hash == std::string::npos) fail("expected ' # <what it is>'");
    e.note = text.substr(hash + 3);
    std::istringstream words(text.substr(0, hash));
    std::string kind;
    if (!(words >> e.sentence >> kind)) fail("expected a sentence and an expectation");
    if (kind == "valid")
      e.kind = GpsCorpusEntry::Kind::kValid;
    else if (kind == "nofix")
      e.kind = GpsCorpusEntry::Kind::kNoFix;
    else if (kind == "refused")
      e.kind = GpsCorpusEntry::Kind::kRefused;
    else
      fail("'" + kind + "': expected valid, nofix or refused");
    bool has_quality = false;
    for (std::string w; words >> w;) {
      if (e.kind == GpsCorpusEntry::Kind::kRefused && e.refused_field.empty())
        e.refused_field = w;
      else if (w.rfind("q=", 0) == 0) {
        e.quality = std::stoi(w.substr(2));
        has_quality = true;
      } else if (w.rfind("lat=", 0) == 0)
        e.latitude_deg = std::stod(w.substr(4));
      else if (w == "gpsd=none")
        e.gpsd_reads = false;
      else
        fail("'" + w + "': unknown word");
    }
    if (e.kind == GpsCorpusEntry::Kind::kRefused && e.refused_field.empty()) fail("refused: which field?");
    if (e.kind != GpsCorpusEntry::Kind::kRefused && !has_quality) fail("expected q=<quality>");
    if (e.kind == GpsCorpusEntry::Kind::kValid && !e.latitude_deg) fail("a valid entry needs lat=<deg>");
    entries.push_back(e);
  }
  return entries;
}

}  // namespace nf::test
