// The installation calibration's campaign (docs/accuracy.md section 5, docs/calibration.md): the
// same runs of the real firmware at model fidelity (random heading and resting angle per run, the
// paper's tilt and dwells) on three units, with common random numbers (run k has the same seed,
// hence the same gyro noise, in every cell):
//   perfect       a perfect mounting, no calibration;
//   uncalibrated  the default unit (index mark 41.7 deg off, FOG axis, scale factor), no calibration;
//   calibrated    the default unit with the factory calibration (sim/calibration/factory.json, from
//                 four reference headings).
// Prints per cell the RMS error with its 95 % interval, the RMS of the sigmas, RMS(error/sigma) and runs
// that gave no heading; and calibrated / perfect. Exit status 1 when a run of the perfect or the
// calibrated unit gave no heading.
//   calibration_campaign [--runs N] [--mode 2pos|4pos] [--dwell-s T] [--threads N] [--seed S] [--json]

#include <atomic>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include <boost/random/mersenne_twister.hpp>
#include <nlohmann/json.hpp>

#include "apps/northfinder/calibration_file.hpp"
#include "apps/northfinder/firmware_sim.hpp"
#include "apps/northfinder/montecarlo.hpp"
#include "apps/northfinder/statistics.hpp"
#include "dsp/math/units.hpp"

namespace {

using nf::app::ScenarioFile;

struct Cell {
  const char* name;
  nf::sim::UnitMounting mounting;
  const char* calibration;
  std::vector<double> errors, sigmas;
  int failures = 0;
  std::vector<std::string> reasons;  // the first few runs that gave no heading
};

}  // namespace

int main(int argc, char** argv) {
  int runs = 1000, threads = 2;
  std::uint64_t seed = 20261219;
  bool json = false;
  ScenarioFile base;
  base.name = "calibration campaign";
  base.flags.mode = "2pos";
  base.flags.dwell_s = 60.0;  // the paper's tilt (4, -3 deg), 39.1 N, f120h-m: the flags' defaults
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto next = [&]() -> std::string {
      if (i + 1 >= argc) {
        std::fprintf(stderr, "%s needs a value\n", a.c_str());
        std::exit(2);
      }
      return argv[++i];
    };
    if (a == "--runs")
      runs = std::atoi(next().c_str());
    else if (a == "--mode")
      base.flags.mode = next();
    else if (a == "--dwell-s")
      base.flags.dwell_s = std::atof(next().c_str());
    else if (a == "--threads")
      threads = std::atoi(next().c_str());
    else if (a == "--seed")
      seed = std::strtoull(next().c_str(), nullptr, 10);
    else if (a == "--json")
      json = true;
    else {
      std::fprintf(stderr, "unknown argument %s (expected --runs, --mode, --dwell-s, --threads, --seed, --json)\n",
                   a.c_str());
      return 2;
    }
  }
  if (runs < 1 || threads < 1 || (base.flags.mode != "2pos" && base.flags.mode != "4pos")) {
    std::fprintf(stderr, "expected --runs >= 1, --threads >= 1, --mode 2pos or 4pos\n");
    return 2;
  }
  std::vector<Cell> cells{{"perfect", nf::sim::UnitMounting::perfect(), "none", {}, {}, 0, {}},
                          {"uncalibrated", nf::sim::UnitMounting::default_unit(), "none", {}, {}, 0, {}},
                          {"calibrated", nf::sim::UnitMounting::default_unit(), "factory", {}, {}, 0, {}}};
  for (Cell& c : cells) {
    c.errors.assign(static_cast<std::size_t>(runs), 0.0);
    c.sigmas.assign(static_cast<std::size_t>(runs), 0.0);
  }
  std::vector<std::vector<bool>> ok(cells.size(), std::vector<bool>(static_cast<std::size_t>(runs), false));
  std::atomic<int> next_run{0}, done{0};
  std::mutex print;
  auto worker = [&] {
    for (int k = next_run++; k < runs; k = next_run++) {
      const std::uint64_t s = nf::app::run_seed(seed, k);
      boost::random::mt19937_64 rng(s);
      const double heading = static_cast<double>(rng() >> 11) * 0x1.0p-53 * 360.0;
      for (std::size_t c = 0; c < cells.size(); ++c) {
        ScenarioFile sc = base;
        sc.flags.heading_deg = heading;
        sc.flags.seed = s;
        sc.mounting = cells[c].mounting;
        sc.calibration = nf::app::resolve_calibration(cells[c].calibration);
        const nf::app::FirmwareRun r = nf::app::run_model_fidelity(sc);
        const auto i = static_cast<std::size_t>(k);
        if (r.error_rad && r.sigma_rad) {
          cells[c].errors[i] = nf::dsp::rad_to_arcsec(*r.error_rad);
          cells[c].sigmas[i] = nf::dsp::rad_to_arcsec(*r.sigma_rad);
          ok[c][i] = true;
        } else {
          std::lock_guard<std::mutex> lock(print);
          if (cells[c].reasons.size() < 5)
            cells[c].reasons.push_back("run " + std::to_string(k) + " (seed " + std::to_string(s) + "): " + r.verdict);
        }
      }
      const int d = ++done;
      if (d % 100 == 0) {
        std::lock_guard<std::mutex> lock(print);
        std::fprintf(stderr, "%d of %d runs\n", d, runs);
      }
    }
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t) pool.emplace_back(worker);
  worker();
  for (std::thread& t : pool) t.join();

  nlohmann::json out;
  out["mode"] = base.flags.mode;
  out["dwell_s"] = base.flags.dwell_s;
  out["runs"] = runs;
  double rms_perfect = 0.0, rms_calibrated = 0.0;
  for (std::size_t c = 0; c < cells.size(); ++c) {
    std::vector<double> e;
    double z2 = 0.0, s2 = 0.0;
    for (std::size_t i = 0; i < static_cast<std::size_t>(runs); ++i) {
      if (!ok[c][i]) {
        ++cells[c].failures;
        continue;
      }
      e.push_back(cells[c].errors[i]);
      z2 += std::pow(cells[c].errors[i] / cells[c].sigmas[i], 2);
      s2 += cells[c].sigmas[i] * cells[c].sigmas[i];
    }
    const nf::app::ErrorStats st = nf::app::error_stats(e);
    const double n = std::max<double>(1.0, static_cast<double>(e.size()));
    out["cells"][cells[c].name] = {{"rms_arcsec", st.rms},
                                   {"rms_low_arcsec", st.rms_low},
                                   {"rms_high_arcsec", st.rms_high},
                                   {"mean_arcsec", st.mean},
                                   {"rms_sigma_arcsec", std::sqrt(s2 / n)},
                                   {"rms_error_over_sigma", std::sqrt(z2 / n)},
                                   {"failures", cells[c].failures}};
    if (c == 0) rms_perfect = st.rms;
    if (c == 2) rms_calibrated = st.rms;
    out["cells"][cells[c].name]["no_heading"] = cells[c].reasons;
    if (!json)
      for (const std::string& why : cells[c].reasons) std::printf("  %s: %s\n", cells[c].name, why.c_str());
    if (!json)
      std::printf(
          "%-13s RMS %9.1f\" [%.1f, %.1f]  mean %+9.1f\"  RMS sigma %6.1f\"  RMS(error/sigma) %7.2f  no heading %d\n",
          cells[c].name, st.rms, st.rms_low, st.rms_high, st.mean, std::sqrt(s2 / n), std::sqrt(z2 / n),
          cells[c].failures);
  }
  out["calibrated_over_perfect"] = rms_calibrated / rms_perfect;
  if (json)
    std::printf("%s\n", out.dump(2).c_str());
  else
    std::printf("%s, %g s dwells, %d runs: calibrated / perfect RMS = %.3f\n", base.flags.mode.c_str(),
                base.flags.dwell_s, runs, rms_calibrated / rms_perfect);
  // A run of the perfect or the calibrated unit without a heading fails the campaign; the
  // uncalibrated unit's (its solver refusing a geometry 41.7 deg off) are its result, reported.
  return cells[0].failures > 0 || cells[2].failures > 0 ? 1 : 0;
}
