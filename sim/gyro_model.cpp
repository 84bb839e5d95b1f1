#include "sim/gyro_model.hpp"

#include <cassert>
#include <cmath>

#include "dsp/math/units.hpp"
#include "sim/flicker.hpp"
#include "sim/noise_theory.hpp"
#include "sim/random.hpp"
#include "sim/slow_drift.hpp"

namespace nf::sim {
namespace {

std::array<GaussMarkovTerm, kFlickerTermCount> flicker_terms_radps(const GyroSpec& s) {
  return flicker_terms(dsp::dph_to_radps(s.bias_instability_dph));
}

double draw_turn_on_bias_radps(const GyroSpec& s, std::uint64_t seed) {
  NormalStream normal(stream_seed(seed, stream::kGyroTurnOn));
  return dsp::dph_to_radps(s.bias_dph + s.bias_repeatability_dph * normal());
}

}  // namespace

struct GyroModel::Impl {
  Impl(const GyroSpec& s, double rate_hz, std::uint64_t seed, double on_s)
      : scale(1.0 + s.scale_factor_ppm * 1e-6),
        bias(draw_turn_on_bias_radps(s, seed)),
        temp_coeff(dsp::dph_to_radps(s.temp_coeff_dph_per_c)),
        white_sigma(dsp::arw_dprh_to_radprs(s.arw_dprh) * std::sqrt(rate_hz)),
        lsb(dsp::dph_to_radps(s.quantization_dph)),
        inv_lsb(lsb > 0.0 ? 1.0 / lsb : 0.0),
        white(stream_seed(seed, stream::kGyroWhite)),
        slow(flicker_terms_radps(s), rrw_dphprh_to_radps_per_rts(s.rrw_dphprh), rate_hz,
             stream_seed(seed, stream::kGyroSlow)) {
    if (s.warmup_dph != 0.0) {
      // The mean of A exp(-t / tau) over each sample interval [t, t + dt): A exp(-t / tau) (1 - d) tau / dt
      // with d = exp(-dt / tau); the next interval's is d times this one's.
      const double dt = 1.0 / rate_hz;
      warmup_decay = std::exp(-dt / s.warmup_tau_s);
      warmup = dsp::dph_to_radps(s.warmup_dph) * std::exp(-on_s / s.warmup_tau_s) * -std::expm1(-dt / s.warmup_tau_s) *
               s.warmup_tau_s / dt;
    }
  }

  // One sample; `offset` is everything added that does not depend on the sample (bias + thermal).
  double step(double true_rate, double offset) {
    double v = scale * true_rate + offset;
    if (warmup != 0.0) {
      v += warmup;
      warmup *= warmup_decay;
    }
    if (slow.active()) v += slow.next();
    if (white_sigma > 0.0) v += white_sigma * white();
    if (lsb > 0.0) {
      const double x = v + carry;
      v = lsb * std::floor(x * inv_lsb + 0.5);
      carry = x - v;
    }
    return v;
  }

  double scale, bias, temp_coeff, white_sigma, lsb, inv_lsb;
  double carry = 0.0;                       // quantization remainder carried to the next sample
  double warmup = 0.0, warmup_decay = 1.0;  // the warm-up's mean over the next sample, its decay per sample
  NormalStream white;
  SlowDrift slow;
};

GyroModel::GyroModel(const GyroSpec& spec, double rate_hz, std::uint64_t seed, double on_s)
    : spec_(spec), rate_hz_(rate_hz) {
  assert(rate_hz > 0.0);
  assert(spec.arw_dprh >= 0.0 && spec.bias_instability_dph >= 0.0 && spec.rrw_dphprh >= 0.0);
  assert(spec.bias_repeatability_dph >= 0.0 && spec.quantization_dph >= 0.0);
  assert(spec.warmup_dph == 0.0 || spec.warmup_tau_s > 0.0);
  assert(on_s >= 0.0);
  impl_ = std::make_shared<Impl>(spec, rate_hz, seed, on_s);
}

GyroModel::GyroModel(const GyroModel& other)
    : spec_(other.spec_), rate_hz_(other.rate_hz_), impl_(std::make_shared<Impl>(*other.impl_)) {}

GyroModel& GyroModel::operator=(const GyroModel& other) {
  if (this != &other) *this = GyroModel(other);
  return *this;
}

double GyroModel::sample(double true_rate_radps, double temp_offset_c) {
  return impl_->step(true_rate_radps, impl_->bias + impl_->temp_coeff * temp_offset_c);
}

void GyroModel::generate(const double* true_rate_radps, double temp_offset_c, double* out, std::size_t n) {
  Impl& m = *impl_;
  const double offset = m.bias + m.temp_coeff * temp_offset_c;
  for (std::size_t i = 0; i < n; ++i) out[i] = m.step(true_rate_radps[i], offset);
}

double GyroModel::turn_on_bias_radps() const { return impl_->bias; }

}  // namespace nf::sim
