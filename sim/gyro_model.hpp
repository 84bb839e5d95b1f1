#pragma once
// FOG error model: what one gyro axis outputs for a true angular rate.
//   out = (1 + scale_factor) * true_rate + bias + warm_up(t) + temp_coeff * dT + flicker + rate_random_walk
//         + white,
// averaged over each sample interval (an integrating sensor) and quantized to the output LSB with
// the remainder carried to the next sample (so no angle is lost to quantization).
// bias = bias_dph + bias_repeatability_dph * N(0,1), drawn once per seed (the turn-on bias).
// warm_up(t) = warmup_dph * exp(-t / warmup_tau_s), t the time since the gyro was switched on: the
// bias settling after power-on (docs/simulation.md "Warm-up").

#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace nf::sim {

// Figures in the units of a gyro data sheet.
struct GyroSpec {
  std::string name;
  double arw_dprh = 0.0;                // angle random walk, deg/sqrt(h)
  double bias_instability_dph = 0.0;    // flicker floor as the data sheet states it (Allan minimum / 0.664)
  double rrw_dphprh = 0.0;              // rate random walk, deg/h/sqrt(h)
  double bias_dph = 0.0;                // constant bias
  double bias_repeatability_dph = 0.0;  // 1-sigma turn-on to turn-on bias, drawn once per seed
  double scale_factor_ppm = 0.0;        // scale-factor error
  double quantization_dph = 0.0;        // output LSB (0: none)
  double temp_coeff_dph_per_c = 0.0;    // bias change per deg C away from the reference temperature
  double warmup_dph = 0.0;              // bias at switch-on above the settled one (either sign)
  double warmup_tau_s = 0.0;            // its exponential time constant (> 0 when warmup_dph != 0)
};

// How long the gyro has been on at the start of a run when the run does not say (the firmware's
// plant and the app's scenarios): half an hour, the warm-up an operator waits for; 0 is a cold start.
inline constexpr double kDefaultGyroOnS = 1800.0;

// The presets `f120h-m` and `tactical`; nullopt for any other name.
std::optional<GyroSpec> gyro_preset(std::string_view name);
std::vector<std::string> gyro_preset_names();

// One gyro axis with its own random streams, all derived from `seed` (the white noise, the slow
// drift and the turn-on bias each have their own, so that e.g. a white-only and a full model of the
// same seed share their white noise). Preconditions (asserted in debug builds): rate_hz > 0, the
// noise figures, repeatability and quantization >= 0, warmup_tau_s > 0 when warmup_dph != 0, on_s >= 0. Models are
// details in docs/simulation.md.
class GyroModel {
 public:
  // `on_s`: how long the gyro has been on when its first sample begins (the warm-up elapsed).
  GyroModel(const GyroSpec& spec, double rate_hz, std::uint64_t seed, double on_s = kDefaultGyroOnS);
  // A copy is an independent model in the same state: it continues with the same outputs as the
  // original would, and drawing from one does not advance the other.
  GyroModel(const GyroModel& other);
  GyroModel& operator=(const GyroModel& other);
  GyroModel(GyroModel&&) noexcept = default;
  GyroModel& operator=(GyroModel&&) noexcept = default;
  ~GyroModel() = default;

  // One output sample (rad/s) for the mean true rate over the sample interval (rad/s) and the
  // sensor temperature offset from its reference (deg C).
  double sample(double true_rate_radps, double temp_offset_c);

  // n samples at a constant temperature offset: out[i] = sample(true_rate[i], temp_offset_c).
  void generate(const double* true_rate_radps, double temp_offset_c, double* out, std::size_t n);

  const GyroSpec& spec() const { return spec_; }
  // The constant bias of this turn-on (bias_dph + bias_repeatability_dph * N(0,1)), rad/s.
  double turn_on_bias_radps() const;
  double rate_hz() const { return rate_hz_; }

 private:
  struct Impl;
  GyroSpec spec_;
  double rate_hz_;
  std::shared_ptr<Impl> impl_;
};

}  // namespace nf::sim
