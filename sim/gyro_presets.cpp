// The gyro presets. The figures are assumptions, not a data sheet: docs/simulation.md derives them
// from the paper's tables 1-3 (two-position errors of 23" and 38" after 2 x 2 min at 39.1 N, the
// spread of its 1-min and 2-min means) and gives the heading errors they predict.
#include <array>

#include "sim/gyro_model.hpp"

namespace nf::sim {
namespace {

GyroSpec f120h_m() {
  GyroSpec s;
  s.name = "f120h-m";
  s.arw_dprh = 0.00035;             // white: 24"-34" after 2 x 2 min (geometry factor 1-1.41), 25"-36" with flicker
  s.bias_instability_dph = 0.001;   // flicker floor 0.00066 deg/h; the white noise falls to it near 17 min
  s.rrw_dphprh = 0.0005;            // crosses the flicker floor after about 5 h
  s.bias_dph = 0.05;                // constant bias (cancels in the differences)
  s.bias_repeatability_dph = 0.01;  // turn-on to turn-on
  s.scale_factor_ppm = 10.0;        // calibrated closed-loop FOG
  s.quantization_dph = 0.0036;      // the frame's LSB, 1e-6 deg/s (DESIGN.md)
  s.temp_coeff_dph_per_c = 0.001;   // residual after the unit's own temperature compensation
  // Warm-up (an assumption, docs/simulation.md "Warm-up"): the bias settles from 0.02 deg/h above
  // its settled value (twice the repeatability) with a 5-minute time constant; 30 minutes after
  // switch-on (kDefaultGyroOnS, 6 time constants) 5e-5 deg/h is left, a tenth of the flicker floor.
  s.warmup_dph = 0.02;
  s.warmup_tau_s = 300.0;
  return s;
}

// About ten times worse on every figure.
GyroSpec tactical() {
  GyroSpec s;
  s.name = "tactical";
  s.arw_dprh = 0.0035;
  s.bias_instability_dph = 0.01;
  s.rrw_dphprh = 0.005;
  s.bias_dph = 0.5;
  s.bias_repeatability_dph = 0.1;
  s.scale_factor_ppm = 100.0;
  s.quantization_dph = 0.036;
  s.temp_coeff_dph_per_c = 0.01;
  s.warmup_dph = 0.2;
  s.warmup_tau_s = 300.0;
  return s;
}

}  // namespace

std::optional<GyroSpec> gyro_preset(std::string_view name) {
  if (name == "f120h-m") return f120h_m();
  if (name == "tactical") return tactical();
  return std::nullopt;
}

std::vector<std::string> gyro_preset_names() { return {"f120h-m", "tactical"}; }

}  // namespace nf::sim
