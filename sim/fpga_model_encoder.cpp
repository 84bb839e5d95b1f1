// The FPGA model's encoder: lazy ADC conversions through the refmodel's interpolator.
#include "sim/fpga_model_impl.hpp"

namespace nf::sim {

void FpgaModel::Impl::enc_sample_at(std::uint64_t clk) {
  sync_plant(clk);
  const EncoderSample s = plant.encoder_sample(seconds(clk));
  const ref::encoder::Sample in{s.sin, s.cos, s.index};
  const ref::encoder::Corrected c = ref::encoder::correct(in, enc.cfg);
  const ref::encoder::Polar pol = ref::encoder::cordic_vector(c.sin, c.cos);
  const std::uint16_t mag = ref::encoder::magnitude(pol.x);
  enc.stats.update(true, c.sin_g, c.cos_g, false);
  enc.tracker.update(true, pol.phase, mag, in.index, enc.cfg.amp_min, enc.cfg.amp_max, false);
  enc.amplitude_now = mag < enc.cfg.amp_min || mag > enc.cfg.amp_max;
  ++enc.sample_count;
  ++stats.adc_samples;
}

// Lazy conversions: the latest instant sampled once, the others counted.
void FpgaModel::Impl::enc_catch_up() {
  if (!adc_en() || now < enc.next) return;
  const std::uint64_t n = (now - enc.next) / enc_period() + 1;
  enc.sample_count += static_cast<std::uint32_t>(n - 1);
  enc_sample_at(enc.next + (n - 1) * enc_period());
  enc.next += n * enc_period();
}

}  // namespace nf::sim
