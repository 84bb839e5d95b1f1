// northfinder montecarlo: RMS error of many simulated runs against the Cramer-Rao bound.

#include <iostream>
#include <memory>
#include <stdexcept>

#include <fmt/format.h>

#include "apps/northfinder/commands.hpp"
#include "apps/northfinder/input_error.hpp"
#include "apps/northfinder/montecarlo.hpp"
#include "apps/northfinder/montecarlo_shard.hpp"
#include "apps/northfinder/plot.hpp"
#include "apps/northfinder/progress.hpp"
#include "apps/northfinder/report.hpp"
#include "apps/northfinder/scenario_flags.hpp"
#include "dsp/math/units.hpp"

namespace nf::app {
namespace {

struct MonteCarloFlags {
  ScenarioFlags scenario;
  int runs = 1000;
  int threads = 0;
  bool json = false;
  std::string shard;  // "K/N": run this share of the campaign and write it to `output`
  std::string output;
  std::vector<std::string> merge_files;
  std::string plot_path;
  std::vector<double> plot_dwells{30, 60, 120, 240, 480};
};

MonteCarloResult campaign(const Scenario& s, const MonteCarloFlags& f, const std::string& label) {
  TerminalProgress progress(label);
  return run_montecarlo(s, MonteCarloOptions{f.runs, f.threads},
                        [&progress](int done, int total) { progress.update(done, total); });
}

// Error against dwell time: the general solver with its interval, the bound, the paper's formula.
void plot_dwell_sweep(const Scenario& base, const MonteCarloFlags& f) {
  PlotSeries general{"general solver (RMS, 95 % interval)", {}, {}, {}, ""};
  PlotSeries crb{"Cramer-Rao bound (white noise)", {}, {}, {}, "lines dashtype 2 linewidth 2"};
  PlotSeries paper{"paper's formula (RMS)", {}, {}, {}, "linespoints"};
  for (double dwell : f.plot_dwells) {
    Scenario s = base;
    s.dwell_s = dwell;
    validate(s);
    const MonteCarloResult m = campaign(s, f, fmt::format("dwell {:g} s", dwell));
    general.x.push_back(dwell);
    general.y.push_back(dsp::rad_to_arcsec(m.general.rms));
    general.y_error.push_back(dsp::rad_to_arcsec(0.5 * (m.general.rms_high - m.general.rms_low)));
    if (m.crb_rad) {
      crb.x.push_back(dwell);
      crb.y.push_back(dsp::rad_to_arcsec(*m.crb_rad));
    }
    if (m.paper) {
      paper.x.push_back(dwell);
      paper.y.push_back(dsp::rad_to_arcsec(m.paper->rms));
    }
    std::cerr << fmt::format("dwell {:6g} s: RMS {:.2f}\"{}\n", dwell, dsp::rad_to_arcsec(m.general.rms),
                             m.crb_rad ? fmt::format(", CRB {:.2f}\"", dsp::rad_to_arcsec(*m.crb_rad)) : "");
  }
  PlotSpec spec;
  spec.title = "Heading error against dwell time: " + scenario_line(base);
  spec.x_label = "dwell per position (s)";
  spec.y_label = "heading error (arcsec)";
  spec.series.push_back(general);
  if (!crb.x.empty()) spec.series.push_back(crb);
  if (!paper.x.empty()) spec.series.push_back(paper);
  write_png(spec, f.plot_path);
  std::cerr << "northfinder: wrote " << f.plot_path << "\n";
}

// Prints the statistics; a campaign with failed runs is not a result to take on trust: its exit
// status says so.
void report(const CampaignLabel& label, const MonteCarloResult& m, bool json) {
  if (json)
    std::cout << montecarlo_json(label, m).dump(2) << "\n";
  else
    std::cout << montecarlo_text(label, m);
  if (m.failures > 0)
    throw std::runtime_error(fmt::format("montecarlo: {} of {} runs failed; the first: {}", m.failures, m.runs,
                                         m.failure_reasons.empty() ? "" : m.failure_reasons.front()));
}

// One shard: its runs' raw outcomes to --output, for `montecarlo merge`.
void run_shard(const Scenario& s, const MonteCarloFlags& f) {
  if (f.output.empty()) throw InputError("", 0, "--output", "--shard writes its runs to --output FILE");
  if (!f.plot_path.empty()) throw InputError("", 0, "--plot", "a shard has no statistics to plot");
  ShardFile file;
  file.campaign = campaign_label(s);
  file.runs = f.runs;
  file.shard = parse_shard(f.shard);
  int first = 0, last = 0;
  shard_range(file.shard, f.runs, first, last);
  file.first_run = first;
  TerminalProgress progress(fmt::format("shard {}", f.shard));
  file.outcomes = run_outcomes(s, first, last, f.threads, [&progress](int d, int t) { progress.update(d, t); });
  write_shard(f.output, file);
  int failed = 0;
  for (const RunOutcome& o : file.outcomes) failed += o.ok ? 0 : 1;
  std::cerr << fmt::format("northfinder: shard {}/{}: runs {}..{} ({} failed) written to {}\n", file.shard.k,
                           file.shard.n, first, last - 1, failed, f.output);
}

void run(const MonteCarloFlags& f) {
  if (f.runs < 2) throw InputError("", 0, "--runs", "expected at least 2 runs");
  if (f.threads < 0) throw InputError("", 0, "--threads", "expected 0 (one per core) or more");
  const Scenario s = build_scenario(f.scenario);
  if (!f.shard.empty()) return run_shard(s, f);
  if (!f.output.empty()) throw InputError("", 0, "--output", "only a --shard K/N run writes its runs to a file");
  report(campaign_label(s), campaign(s, f, "montecarlo"), f.json);
  if (!f.plot_path.empty()) plot_dwell_sweep(s, f);
}

// The statistics of a campaign run in shards: the same as the unsharded run's, bit for bit.
void merge(const MonteCarloFlags& f) {
  std::vector<ShardFile> shards;
  for (const std::string& path : f.merge_files) shards.push_back(read_shard(path));
  const std::vector<RunOutcome> outcomes = join_shards(shards, f.merge_files);
  report(shards.front().campaign, summarize_outcomes(outcomes), f.json);
}

}  // namespace

void add_montecarlo_command(CLI::App& app) {
  auto flags = std::make_shared<MonteCarloFlags>();
  CLI::App* cmd =
      app.add_subcommand("montecarlo", "many simulated runs: RMS error, its interval, the Cramer-Rao bound");
  add_scenario_flags(*cmd, flags->scenario);
  cmd->add_option("--runs", flags->runs, "number of runs")->capture_default_str();
  cmd->add_option("--threads", flags->threads, "worker threads (0: one per core)")->capture_default_str();
  cmd->add_flag("--json", flags->json, "print one JSON object");
  cmd->add_option("--plot", flags->plot_path, "also sweep the dwell time and plot error against it (PNG)");
  cmd->add_option("--plot-dwells", flags->plot_dwells, "dwell times of the sweep, s")
      ->delimiter(',')
      ->capture_default_str();
  cmd->add_option("--shard", flags->shard, "K/N: run the K-th of N equal shares of the runs (with --output)");
  cmd->add_option("--output", flags->output, "the shard's raw run results (JSON, for `montecarlo merge`)");
  cmd->require_subcommand(0, 1);
  CLI::App* merge_cmd =
      cmd->add_subcommand("merge", "join shard files: the statistics of the whole campaign, as one run prints them");
  merge_cmd->add_option("FILES", flags->merge_files, "the shard files (every shard of one campaign)")->required();
  merge_cmd->add_flag("--json", flags->json, "print one JSON object");
  merge_cmd->callback([flags] { merge(*flags); });
  cmd->callback([flags, merge_cmd] {
    if (!merge_cmd->parsed()) run(*flags);
  });
}

}  // namespace nf::app
