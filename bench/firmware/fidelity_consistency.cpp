// The model-fidelity side of the comparison between the two fidelities: the rtl-fidelity run's
// scenario (short-run timing and dwells) on the FPGA model over many seeds. The rtl-fidelity runs
// (vp) must fall inside this distribution: same firmware, same plant, statistically the
// same answer. Prints RMS error, mean reported sigma, their ratio and the share within 3 sigma.
//   fidelity_consistency [SCENARIO.json] [--runs N]      (default: heading 30, 2POS, 0.5 s dwells)

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "apps/northfinder/firmware_sim.hpp"
#include "dsp/math/units.hpp"

int main(int argc, char** argv) {
  nf::app::ScenarioFile s;
  s.name = "the rtl-fidelity CTest's run";
  s.flags.heading_deg = 30.0;
  s.rtl_dwell_s = 0.5;
  int runs = 200;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--runs" && i + 1 < argc)
      runs = std::atoi(argv[++i]);
    else
      s = nf::app::load_scenario_file(a);
  }
  double sum_e2 = 0, sum_sigma = 0, sum_z2 = 0;
  int within3 = 0, answered = 0;
  for (int k = 0; k < runs; ++k) {
    s.flags.seed = 1000 + static_cast<std::uint64_t>(k);
    const nf::app::FirmwareRun r = nf::app::run_model_fidelity(s, {}, nf::app::Fidelity::kRtl);
    if (!r.error_rad || !r.sigma_rad) continue;
    ++answered;
    const double e = nf::dsp::rad_to_arcsec(*r.error_rad), sg = nf::dsp::rad_to_arcsec(*r.sigma_rad);
    sum_e2 += e * e;
    sum_sigma += sg;
    sum_z2 += (e / sg) * (e / sg);
    if (std::abs(e) <= 3 * sg) ++within3;
  }
  if (answered == 0) {
    std::printf("no run gave a heading\n");
    return 1;
  }
  std::printf("%s at model fidelity with rtl timing: %d of %d runs gave a heading\n", s.name.c_str(), answered, runs);
  std::printf("RMS error %.1f\", mean sigma %.1f\", RMS/sigma %.3f, RMS(error/sigma) %.3f, within 3 sigma %.1f %%\n",
              std::sqrt(sum_e2 / answered), sum_sigma / answered, std::sqrt(sum_e2 / answered) / (sum_sigma / answered),
              std::sqrt(sum_z2 / answered), 100.0 * within3 / answered);
  return 0;
}
