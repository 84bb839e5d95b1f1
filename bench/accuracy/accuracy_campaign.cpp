// Accuracy campaign of issue 2 (docs/accuracy.md is its output): Monte Carlo runs of the
// model-fidelity workflow that measure
//   1. efficiency: the general solver's RMS error against the Cramer-Rao bound with a white-noise
//      gyro, 4- and 8-position schemes (target: within 10 %), with the paper's formulas beside it;
//   2. tilt: a 4 deg pitch, -3 deg roll base against a level one, compensated and not;
//   3. the paper's set-up (tables 1-3): f120h-m, two positions, 1 and 2 min dwells, headings 0/45/90;
//   4. accuracy per minute of gyro time: the same 4 minutes spent in 2, 4 or 8 positions.
// Usage: accuracy_campaign [--runs N] [--rate-hz F] [--only SECTION] ; prints Markdown.

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include <fmt/format.h>

#include "apps/northfinder/gyro_spec_file.hpp"
#include "apps/northfinder/montecarlo.hpp"
#include "apps/northfinder/progress.hpp"
#include "dsp/math/units.hpp"

namespace {

using nf::app::MonteCarloResult;
using nf::app::Scenario;
using nf::dsp::deg_to_rad;
using nf::dsp::rad_to_arcsec;

struct Settings {
  int runs = 1000;
  double rate_hz = 1000.0;
  std::string only;
};

Scenario base(const Settings& st, const char* gyro, bool white) {
  Scenario s;
  s.gyro = nf::app::resolve_gyro(gyro);
  if (white) s.gyro = nf::app::white_noise_only(s.gyro);
  s.rate_hz = st.rate_hz;
  return s;
}

Scenario with_mode(Scenario s, nf::dsp::Mode mode, int n) {
  s.plan.mode = mode;
  s.plan.positions = n;
  return s;
}

MonteCarloResult run(const Scenario& s, const Settings& st, const std::string& label) {
  nf::app::TerminalProgress progress(label);
  return nf::app::run_montecarlo(s, nf::app::MonteCarloOptions{st.runs, 0},
                                 [&](int d, int t) { progress.update(d, t); });
}

std::string arcsec(double rad) { return fmt::format("{:.2f}\"", rad_to_arcsec(rad)); }
std::string opt_arcsec(const std::optional<nf::app::ErrorStats>& s) { return s ? arcsec(s->rms) : "n/a"; }

std::string ci(const nf::app::ErrorStats& s) {
  return fmt::format("{:.2f}\" [{:.2f}, {:.2f}]", rad_to_arcsec(s.rms), rad_to_arcsec(s.rms_low),
                     rad_to_arcsec(s.rms_high));
}

std::string ratio(const MonteCarloResult& m) {
  if (!m.crb_rad) return "n/a";
  return fmt::format("{:.3f} [{:.3f}, {:.3f}]", m.general.rms / *m.crb_rad, m.general.rms_low / *m.crb_rad,
                     m.general.rms_high / *m.crb_rad);
}

void efficiency(const Settings& st) {
  std::printf("## 1. Efficiency against the Cramer-Rao bound (white-noise gyro)\n\n");
  std::printf(
      "f120h-m white noise only, heading 30 deg, pitch 4 deg, roll -3 deg, 39.1 N, latitude known, "
      "60 s dwells, %d runs each.\n\n",
      st.runs);
  std::printf(
      "| scheme | general solver RMS [95 %%] | CRB | RMS/CRB [95 %%] | error/sigma RMS | paper eq. (8) RMS (level "
      "formula) | failures |\n");
  std::printf("|---|---|---|---|---|---|---|\n");
  for (int n : {4, 8}) {
    Scenario s = base(st, "f120h-m", true);
    s.heading_rad = deg_to_rad(30.0);
    s = n == 4 ? with_mode(s, nf::dsp::Mode::FourPosition, 4) : with_mode(s, nf::dsp::Mode::NPosition, n);
    const MonteCarloResult m = run(s, st, fmt::format("{}-position", n));
    std::printf("| %d-position | %s | %s | %s | %.3f | %s | %d |\n", n, ci(m.general).c_str(),
                m.crb_rad ? arcsec(*m.crb_rad).c_str() : "n/a", ratio(m).c_str(), m.normalized_rms,
                opt_arcsec(m.paper).c_str(), m.failures);
  }
  std::printf("\n");
}

void tilt(const Settings& st) {
  std::printf("## 2. Tilted base against a level one\n\n");
  std::printf(
      "f120h-m white noise only, heading 30 deg, 39.1 N, 60 s dwells, %d runs each. \"tilt ignored\" is the "
      "general solver told the base is level; eq. (2) is the paper's level formula.\n\n",
      st.runs);
  std::printf(
      "| scheme | base | general solver RMS [95 %%] | RMS/CRB | tilt ignored | paper compensated (15)/(8) | paper "
      "level (2) |\n");
  std::printf("|---|---|---|---|---|---|---|\n");
  for (nf::dsp::Mode mode : {nf::dsp::Mode::TwoPosition, nf::dsp::Mode::FourPosition}) {
    for (bool tilted : {false, true}) {
      Scenario s = with_mode(base(st, "f120h-m", true), mode, mode == nf::dsp::Mode::TwoPosition ? 2 : 4);
      s.heading_rad = deg_to_rad(30.0);
      s.pitch_rad = tilted ? deg_to_rad(4.0) : 0.0;
      s.roll_rad = tilted ? deg_to_rad(-3.0) : 0.0;
      const MonteCarloResult m =
          run(s, st, fmt::format("{} {}", nf::app::mode_name(mode), tilted ? "tilted" : "level"));
      std::printf("| %s | %s | %s | %s | %s | %s | %s |\n", nf::app::mode_name(mode),
                  tilted ? "pitch 4, roll -3" : "level", ci(m.general).c_str(), ratio(m).c_str(),
                  opt_arcsec(m.uncompensated).c_str(), opt_arcsec(m.paper).c_str(),
                  mode == nf::dsp::Mode::TwoPosition ? opt_arcsec(m.paper_uncompensated).c_str() : "n/a");
    }
  }
  std::printf("\n");
}

void paper_setup(const Settings& st) {
  std::printf("## 3. The paper's set-up (section 4.3, tables 1-3)\n\n");
  std::printf(
      "Full f120h-m model, two positions with the paper's first-position rule, pitch 4 deg, roll -3 deg, "
      "39.1 N, %d runs each. The paper reports one run per cell.\n\n",
      st.runs);
  std::printf(
      "| heading | dwell | general solver RMS [95 %%] | reported 1-sigma | paper eq. (15) RMS | paper's table |\n");
  std::printf("|---|---|---|---|---|---|\n");
  const char* reported[3][2] = {{"1.6'", "23\""}, {"1.8'", "38\""}, {"2.1\"", "2.0\""}};
  const double headings[3] = {0.0, 45.0, 90.0};
  for (int h = 0; h < 3; ++h) {
    for (int d = 0; d < 2; ++d) {
      Scenario s = base(st, "f120h-m", false);
      s.heading_rad = deg_to_rad(headings[h]);
      s.dwell_s = d == 0 ? 60.0 : 120.0;
      const MonteCarloResult m = run(s, st, fmt::format("heading {} dwell {}", headings[h], s.dwell_s));
      std::printf("| %g deg | %g s | %s | %s | %s | %s |\n", headings[h], s.dwell_s, ci(m.general).c_str(),
                  arcsec(m.mean_sigma_rad).c_str(), opt_arcsec(m.paper).c_str(), reported[h][d]);
    }
  }
  std::printf("\n");
}

void per_minute(const Settings& st) {
  std::printf("## 4. Accuracy per minute of gyro time\n\n");
  std::printf(
      "Full f120h-m model, 4 minutes of dwell in total, pitch 4 deg, roll -3 deg, 39.1 N, headings drawn "
      "at 0, 30, 60, 90 deg, %d runs each.\n\n",
      st.runs);
  std::printf(
      "| scheme | heading | general solver RMS [95 %%] | paper formula RMS (2 positions: eq. 15; 4: eq. 8) "
      "|\n|---|---|---|---|\n");
  struct Scheme {
    const char* name;
    nf::dsp::Mode mode;
    int n;
    double dwell;
    nf::dsp::FirstPositionRule rule;
  };
  const Scheme schemes[] = {
      {"2 x 120 s, paper rule", nf::dsp::Mode::TwoPosition, 2, 120.0, nf::dsp::FirstPositionRule::Paper},
      {"2 x 120 s, optimal first position", nf::dsp::Mode::TwoPosition, 2, 120.0, nf::dsp::FirstPositionRule::Optimal},
      {"4 x 60 s", nf::dsp::Mode::FourPosition, 4, 60.0, nf::dsp::FirstPositionRule::Paper},
      {"8 x 30 s", nf::dsp::Mode::NPosition, 8, 30.0, nf::dsp::FirstPositionRule::Paper},
  };
  for (const Scheme& sc : schemes) {
    for (double heading : {0.0, 30.0, 60.0, 90.0}) {
      Scenario s = with_mode(base(st, "f120h-m", false), sc.mode, sc.n);
      s.plan.first_position = sc.rule;
      s.dwell_s = sc.dwell;
      s.heading_rad = deg_to_rad(heading);
      const MonteCarloResult m = run(s, st, fmt::format("{} heading {}", sc.name, heading));
      std::printf("| %s | %g deg | %s | %s |\n", sc.name, heading, ci(m.general).c_str(), opt_arcsec(m.paper).c_str());
    }
  }
  std::printf("\n");
}

}  // namespace

int main(int argc, char** argv) {
  Settings st;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--runs" && i + 1 < argc)
      st.runs = std::atoi(argv[++i]);
    else if (a == "--rate-hz" && i + 1 < argc)
      st.rate_hz = std::atof(argv[++i]);
    else if (a == "--only" && i + 1 < argc)
      st.only = argv[++i];
    else {
      std::fprintf(stderr, "usage: accuracy_campaign [--runs N] [--rate-hz F] [--only efficiency|tilt|paper|minute]\n");
      return 2;
    }
  }
  if (st.runs < 30 || !(st.rate_hz > 0.0)) {
    std::fprintf(stderr, "accuracy_campaign: --runs must be >= 30 and --rate-hz > 0\n");
    return 2;
  }
  std::printf(
      "# Accuracy campaign\n\nGenerated by `build/bench/bench/accuracy/accuracy_campaign --runs %d "
      "--rate-hz %g`; intervals are 95 %% confidence intervals of the RMS.\n\n",
      st.runs, st.rate_hz);
  if (st.only.empty() || st.only == "efficiency") efficiency(st);
  if (st.only.empty() || st.only == "tilt") tilt(st);
  if (st.only.empty() || st.only == "paper") paper_setup(st);
  if (st.only.empty() || st.only == "minute") per_minute(st);
  return 0;
}
