// The real firmware against the plant through the FPGA model (model fidelity), at the paper's
// set-up (section 4.3: pitch 4 deg, roll -3 deg, 39.1 N, the f120h-m preset): two-position and
// four-position seeks at headings 0, 45 and 90 deg over several seeds. Prints, per case, the wall
// time per run (this build), the simulated time, the heading error's RMS against the firmware's
// own 1-sigma, and how many runs fell within 2 and 3 sigma.
//   firmware_campaign [seeds=10] [dwell_s=60]
#include <cmath>
#include <ctime>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "dsp/app/firmware.hpp"
#include "dsp/math/units.hpp"
#include "sim/model_run.hpp"

namespace {

using nf::dsp::app::Firmware;
using nf::dsp::app::FirmwareConfig;
using nf::dsp::app::State;
constexpr double kDeg = 3.14159265358979323846 / 180.0;

}  // namespace

int main(int argc, char** argv) {
  const int seeds = argc > 1 ? std::atoi(argv[1]) : 10;
  const double dwell = argc > 2 ? std::atof(argv[2]) : 60.0;
  std::printf(
      "| mode | heading | runs | done | wall s/run (mean, max) | CPU s/run | sim s/run | RMS error \" | mean sigma \" "
      "| RMS/sigma | within 2 / 3 sigma |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|---|\n");
  for (const char* mode : {"2POS", "4POS"}) {
    for (double heading : {0.0, 45.0, 90.0}) {
      int done = 0, in2 = 0, in3 = 0;
      double wall = 0, wall_max = 0, sim = 0, err2 = 0, sig = 0, z2 = 0;
      const std::clock_t cpu0 = std::clock();
      for (int s = 1; s <= seeds; ++s) {
        nf::sim::PlantConfig pc;
        pc.latitude_rad = 39.1 * kDeg;
        pc.longitude_rad = 116.3 * kDeg;
        pc.base.heading_rad = heading * kDeg;
        pc.base.pitch_rad = 4 * kDeg;
        pc.base.roll_rad = -3 * kDeg;
        pc.gyro = *nf::sim::gyro_preset("f120h-m");
        pc.seed = static_cast<std::uint64_t>(s) * 1000 + static_cast<std::uint64_t>(heading);
        double h = 0, sigma = 0;
        bool ok = false;
        nf::sim::RunSetup setup;
        setup.plant = pc;
        setup.host.seek_command = std::string("SEEK,") + mode + "," + std::to_string(static_cast<int>(dwell));
        setup.max_time_s = 20.0 + 6.0 * dwell;
        const nf::sim::ModelRun r = nf::sim::run_on_model<Firmware>(
            setup, FirmwareConfig{}, [&](const Firmware& fw, nf::sim::FpgaModel&, nf::sim::Plant&) {
              ok = fw.state() == State::kDone && fw.result() != nullptr;
              if (ok) {
                h = fw.result()->heading_rad;
                sigma = fw.result()->sigma_rad;
              }
            });
        wall += r.run.wall_s;
        wall_max = std::max(wall_max, r.run.wall_s);
        sim += r.run.sim_s;
        if (!ok) continue;
        ++done;
        const double e = nf::dsp::wrap_pi(h - r.truth_heading_rad);
        err2 += e * e;
        sig += sigma;
        z2 += (e / sigma) * (e / sigma);
        in2 += std::abs(e) <= 2 * sigma;
        in3 += std::abs(e) <= 3 * sigma;
      }
      const double cpu = static_cast<double>(std::clock() - cpu0) / CLOCKS_PER_SEC / seeds;
      const double n = done > 0 ? done : 1;
      std::printf("| %s %g s | %g | %d | %d | %.3f, %.3f | %.3f | %.1f | %.1f | %.1f | %.2f | %d / %d |\n", mode, dwell,
                  heading, seeds, done, wall / seeds, wall_max, cpu, sim / seeds, std::sqrt(err2 / n) / kDeg * 3600,
                  sig / n / kDeg * 3600, std::sqrt(z2 / n), in2, in3);
      std::fflush(stdout);
    }
  }
  return 0;
}
