#include "apps/northfinder/montecarlo_shard.hpp"

#include <fstream>
#include <optional>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "apps/northfinder/input_error.hpp"
#include "apps/northfinder/json_file.hpp"
#include "dsp/northfinding/plan.hpp"

namespace nf::app {
namespace {

constexpr const char* kFormat = "northfinder-montecarlo-shard-1";

void put(nlohmann::json& j, const char* key, const std::optional<double>& v) {
  if (v) j[key] = *v;
}

std::optional<double> get(const JsonFile& f, const std::string& pointer) { return f.optional_number(pointer); }

int integer(const JsonFile& f, const std::string& pointer, int min) {
  const double v = f.number(pointer);
  if (v != static_cast<double>(static_cast<long long>(v)) || v < min || v > 1e9)
    f.fail(pointer, fmt::format("expected an integer >= {}", min));
  return static_cast<int>(v);
}

}  // namespace

Shard parse_shard(const std::string& text) {
  Shard s;
  char slash = 0;
  std::size_t used = 0;
  try {
    s.k = std::stoi(text, &used);
    if (used < text.size()) slash = text[used];
    const std::string rest = text.substr(used + 1);
    std::size_t used_n = 0;
    s.n = std::stoi(rest, &used_n);
    if (used_n != rest.size()) slash = 0;
  } catch (const std::exception&) {
    slash = 0;
  }
  if (slash != '/' || s.n < 1 || s.k < 1 || s.k > s.n)
    throw InputError("", 0, "--shard", "'" + text + "': expected K/N with 1 <= K <= N (e.g. 3/8)");
  return s;
}

void shard_range(const Shard& shard, int runs, int& first, int& last) {
  const auto bound = [&](int k) { return static_cast<int>(static_cast<long long>(runs) * k / shard.n); };
  first = bound(shard.k - 1);
  last = bound(shard.k);
}

void write_shard(const std::string& path, const ShardFile& s) {
  nlohmann::json j;
  j["format"] = kFormat;
  j["campaign"] = {{"scenario", s.campaign.scenario},   {"mode", mode_name(s.campaign.mode)},
                   {"positions", s.campaign.positions}, {"dwell_s", s.campaign.dwell_s},
                   {"seed", s.campaign.seed},           {"runs", s.runs}};
  j["shard"] = s.shard.k;
  j["shards"] = s.shard.n;
  j["first_run"] = s.first_run;
  nlohmann::json out = nlohmann::json::array();
  for (const RunOutcome& o : s.outcomes) {
    nlohmann::json r;
    r["ok"] = o.ok;
    if (!o.ok) {
      r["failure"] = o.failure;
    } else {
      r["error"] = o.error;
      r["sigma"] = o.sigma;
      if (o.has_crb) r["crb"] = o.crb;
      put(r, "paper", o.paper);
      put(r, "paper_uncompensated", o.paper_uncompensated);
      put(r, "uncompensated", o.uncompensated);
      r["gyro_time_s"] = o.gyro_time;
      r["duration_s"] = o.duration;
    }
    out.push_back(r);
  }
  j["outcomes"] = out;
  std::ofstream file(path);
  if (!file) throw InputError(path, 0, "--output", "cannot write the file");
  // nlohmann writes each double with the fewest digits that read back to the same double.
  file << j.dump(1) << "\n";
  if (!file) throw InputError(path, 0, "--output", "cannot write the file");
}

ShardFile read_shard(const std::string& path) {
  const JsonFile f = JsonFile::load(path);
  f.only_keys("", {"format", "campaign", "shard", "shards", "first_run", "outcomes"});
  if (f.string("/format") != kFormat) f.fail("/format", std::string("expected \"") + kFormat + "\"");
  f.only_keys("/campaign", {"scenario", "mode", "positions", "dwell_s", "seed", "runs"});
  ShardFile s;
  s.campaign.scenario = f.string("/campaign/scenario");
  const std::string mode = f.string("/campaign/mode");
  if (mode == "2pos")
    s.campaign.mode = dsp::Mode::TwoPosition;
  else if (mode == "4pos")
    s.campaign.mode = dsp::Mode::FourPosition;
  else if (mode == "npos")
    s.campaign.mode = dsp::Mode::NPosition;
  else
    f.fail("/campaign/mode", "expected 2pos, 4pos or npos");
  s.campaign.positions = integer(f, "/campaign/positions", 2);
  s.campaign.dwell_s = f.number("/campaign/dwell_s");
  const nlohmann::json& seed = f.at("/campaign/seed");
  if (!seed.is_number_unsigned()) f.fail("/campaign/seed", "expected an unsigned integer");
  s.campaign.seed = seed.get<std::uint64_t>();
  s.runs = integer(f, "/campaign/runs", 1);
  s.shard.k = integer(f, "/shard", 1);
  s.shard.n = integer(f, "/shards", 1);
  if (s.shard.k > s.shard.n) f.fail("/shard", "is beyond the number of shards");
  s.first_run = integer(f, "/first_run", 0);
  int first = 0, last = 0;
  shard_range(s.shard, s.runs, first, last);
  const nlohmann::json& outcomes = f.array("/outcomes");
  if (s.first_run != first || static_cast<int>(outcomes.size()) != last - first)
    f.fail("/outcomes", fmt::format("shard {}/{} of {} runs holds runs {}..{}, not {} from {}", s.shard.k, s.shard.n,
                                    s.runs, first, last - 1, outcomes.size(), s.first_run));
  for (std::size_t i = 0; i < outcomes.size(); ++i) {
    const std::string p = "/outcomes/" + std::to_string(i);
    RunOutcome o;
    const nlohmann::json& ok = f.at(p + "/ok");
    if (!ok.is_boolean()) f.fail(p + "/ok", "expected true or false");
    o.ok = ok.get<bool>();
    if (!o.ok) {
      f.only_keys(p, {"ok", "failure"});
      o.failure = f.string(p + "/failure");
    } else {
      f.only_keys(p, {"ok", "error", "sigma", "crb", "paper", "paper_uncompensated", "uncompensated", "gyro_time_s",
                      "duration_s"});
      o.error = f.number(p + "/error");
      o.sigma = f.number(p + "/sigma");
      if (auto crb = get(f, p + "/crb")) {
        o.crb = *crb;
        o.has_crb = true;
      }
      o.paper = get(f, p + "/paper");
      o.paper_uncompensated = get(f, p + "/paper_uncompensated");
      o.uncompensated = get(f, p + "/uncompensated");
      o.gyro_time = f.number(p + "/gyro_time_s");
      o.duration = f.number(p + "/duration_s");
    }
    s.outcomes.push_back(std::move(o));
  }
  return s;
}

std::vector<RunOutcome> join_shards(const std::vector<ShardFile>& shards, const std::vector<std::string>& paths) {
  if (shards.empty()) throw InputError("", 0, "FILES", "expected the shard files to merge");
  const ShardFile& a = shards.front();
  std::vector<int> from(static_cast<std::size_t>(a.shard.n), -1);
  for (std::size_t i = 0; i < shards.size(); ++i) {
    const ShardFile& s = shards[i];
    const bool same = s.campaign.scenario == a.campaign.scenario && s.campaign.mode == a.campaign.mode &&
                      s.campaign.positions == a.campaign.positions && s.campaign.dwell_s == a.campaign.dwell_s &&
                      s.campaign.seed == a.campaign.seed && s.runs == a.runs && s.shard.n == a.shard.n;
    if (!same)
      throw InputError(paths[i], 0, "campaign",
                       "not the campaign of " + paths.front() + " (scenario, seed, runs and shard count must agree)");
    int& slot = from[static_cast<std::size_t>(s.shard.k - 1)];
    if (slot >= 0)
      throw InputError(
          paths[i], 0, "shard",
          fmt::format("shard {}/{} is also {}", s.shard.k, s.shard.n, paths[static_cast<std::size_t>(slot)]));
    slot = static_cast<int>(i);
  }
  std::vector<RunOutcome> all;
  all.reserve(static_cast<std::size_t>(a.runs));
  for (int k = 0; k < a.shard.n; ++k) {
    const int i = from[static_cast<std::size_t>(k)];
    if (i < 0) throw InputError("", 0, "FILES", fmt::format("shard {}/{} is missing", k + 1, a.shard.n));
    const std::vector<RunOutcome>& o = shards[static_cast<std::size_t>(i)].outcomes;
    all.insert(all.end(), o.begin(), o.end());
  }
  return all;
}

}  // namespace nf::app
