// northfinder montecarlo: RMS error of many simulated runs against the Cramer-Rao bound.

#include <iostream>
#include <memory>
#include <stdexcept>

#include <fmt/format.h>

#include "apps/northfinder/commands.hpp"
#include "apps/northfinder/input_error.hpp"
#include "apps/northfinder/montecarlo.hpp"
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

void run(const MonteCarloFlags& f) {
  if (f.runs < 2) throw InputError("", 0, "--runs", "expected at least 2 runs");
  if (f.threads < 0) throw InputError("", 0, "--threads", "expected 0 (one per core) or more");
  const Scenario s = build_scenario(f.scenario);
  const MonteCarloResult m = campaign(s, f, "montecarlo");
  if (f.json)
    std::cout << montecarlo_json(s, m).dump(2) << "\n";
  else
    std::cout << montecarlo_text(s, m);
  // A campaign with failed runs is not a result to take on trust: its exit status says so.
  if (m.failures > 0)
    throw std::runtime_error(fmt::format("montecarlo: {} of {} runs failed; the first: {}", m.failures, m.runs,
                                         m.failure_reasons.empty() ? "" : m.failure_reasons.front()));
  if (!f.plot_path.empty()) plot_dwell_sweep(s, f);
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
  cmd->callback([flags] { run(*flags); });
}

}  // namespace nf::app
