#pragma once
// A campaign split over machines: `montecarlo --shard K/N --output FILE` runs its share of the run
// indices and writes their raw outcomes; `montecarlo merge FILES...` joins the shards and gives
// the statistics the unsharded campaign gives, bit for bit (the outcomes are joined in run order
// and every double is written so that it reads back exactly).
//
// Shard file (JSON): {"format": "northfinder-montecarlo-shard-1", "campaign": {"scenario", "mode",
// "positions", "dwell_s", "seed", "runs"}, "shard": K, "shards": N, "first_run": i, "outcomes":
// [{"ok", "failure", "error", "sigma", "crb", "paper", "paper_uncompensated", "uncompensated",
// "gyro_time_s", "duration_s"}, ...]} (angles in rad, absent where the run has none).

#include <string>
#include <vector>

#include "apps/northfinder/montecarlo.hpp"

namespace nf::app {

struct Shard {
  int k = 1, n = 1;  // shard K of N (1-based)
};

// "K/N" with 1 <= K <= N; throws InputError naming --shard.
Shard parse_shard(const std::string& text);

// The run indices [first, last) of shard K of N of a campaign of `runs`.
void shard_range(const Shard& shard, int runs, int& first, int& last);

struct ShardFile {
  CampaignLabel campaign;
  int runs = 0;
  Shard shard;
  int first_run = 0;
  std::vector<RunOutcome> outcomes;
};

void write_shard(const std::string& path, const ShardFile& shard);
ShardFile read_shard(const std::string& path);

// The outcomes of every run, in run order, from shards of one campaign. Throws InputError (file
// and field) for shards of different campaigns, a shard given twice, or one missing.
std::vector<RunOutcome> join_shards(const std::vector<ShardFile>& shards, const std::vector<std::string>& paths);

}  // namespace nf::app
