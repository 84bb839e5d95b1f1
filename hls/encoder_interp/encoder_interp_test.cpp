// C-simulation test of the encoder_interp HLS kernel: every call's outputs against the refmodel
// nf::ref::encoder::EncoderInterp (one sample per call, the same semantics), bit for bit, on
// directed stimulus (octant boundaries, turns both ways, configuration extremes, faults, clears,
// gaps) and random samples. Exit status 0 means the kernel matched (the Vitis HLS csim
// convention; run_hls.tcl runs this same file). Seed: NF_SEED or 1; samples: argv[1] or 10^6.

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>

#include "encoder_interp.hpp"
#include "refmodel/encoder/encoder_interp.hpp"
#include "testbench/common/rng.hpp"

namespace {

namespace ref = nf::ref::encoder;
namespace k = nf::hls::encoder;

constexpr double kPi = 3.14159265358979323846;

struct Checker {
  ref::EncoderInterp model;
  std::uint64_t calls = 0;
  std::uint64_t mismatches = 0;
  std::uint64_t faults_seen = 0;

  bool step(const ref::Input& in) {
    ++calls;
    const k::Config cfg{in.cfg.sin_offset, in.cfg.cos_offset, in.cfg.sin_gain, in.cfg.cos_gain,
                        in.cfg.quad,       in.cfg.amp_min,    in.cfg.amp_max};
    k::Output m{};
    k::Stats st{};
    encoder_interp(in.valid, in.sample.sin, in.sample.cos, in.sample.index, cfg, in.clear, in.stat_clear, m, st);
    const ref::Result r = model.step(in);
    const std::int64_t got[] = {m.valid,
                                m.phase.to_int64(),
                                m.position.to_int64(),
                                m.magnitude.to_int64(),
                                m.index_position.to_int64(),
                                m.index_seen,
                                m.fault_amplitude,
                                m.fault_overspeed,
                                st.sin_min.to_int64(),
                                st.sin_max.to_int64(),
                                st.cos_min.to_int64(),
                                st.cos_max.to_int64(),
                                st.sum_min.to_int64(),
                                st.sum_max.to_int64(),
                                st.diff_min.to_int64(),
                                st.diff_max.to_int64()};
    const std::int64_t want[] = {r.out.valid,          r.out.phase,      r.out.position,        r.out.magnitude,
                                 r.out.index_position, r.out.index_seen, r.out.fault_amplitude, r.out.fault_overspeed,
                                 r.stats.sin.min,      r.stats.sin.max,  r.stats.cos.min,       r.stats.cos.max,
                                 r.stats.sum.min,      r.stats.sum.max,  r.stats.diff.min,      r.stats.diff.max};
    static const char* const names[] = {"valid",          "phase",      "position",        "magnitude",
                                        "index_position", "index_seen", "fault_amplitude", "fault_overspeed",
                                        "sin_min",        "sin_max",    "cos_min",         "cos_max",
                                        "sum_min",        "sum_max",    "diff_min",        "diff_max"};
    bool ok = true;
    for (int i = 0; i < 16; ++i) ok = ok && got[i] == want[i];
    faults_seen += (r.out.fault_amplitude || r.out.fault_overspeed) ? 1 : 0;
    if (!ok && mismatches++ == 0) {
      std::printf(
          "FAIL: first mismatch at call %llu: valid %d sin %d cos %d index %d offsets %d/%d gains %u/%u quad %d "
          "window [%u, %u] clear %d stat_clear %d\n",
          static_cast<unsigned long long>(calls), in.valid, in.sample.sin, in.sample.cos, in.sample.index,
          in.cfg.sin_offset, in.cfg.cos_offset, in.cfg.sin_gain, in.cfg.cos_gain, in.cfg.quad, in.cfg.amp_min,
          in.cfg.amp_max, in.clear, in.stat_clear);
      for (int i = 0; i < 16; ++i) {
        std::printf("  %c %-16s kernel %lld  refmodel %lld\n", got[i] == want[i] ? ' ' : '*', names[i],
                    static_cast<long long>(got[i]), static_cast<long long>(want[i]));
      }
    }
    return ok;
  }
};

std::int16_t clip16(double v) {
  const double r = std::nearbyint(v);
  return static_cast<std::int16_t>(r > 32767 ? 32767 : (r < -32768 ? -32768 : r));
}

// An integer input of magnitude ~r whose refmodel phase (neutral configuration) is exactly `phase`.
ref::Input with_phase(std::uint16_t phase, double r, const ref::Config& cfg) {
  for (int k = 0; k < 4000; ++k) {
    const double a = 2 * kPi * (phase + (k % 2 == 0 ? 1 : -1) * (k / 2) * 0.05) / 65536.0;
    ref::Input in;
    in.valid = true;
    in.cfg = cfg;
    in.sample.sin = clip16(r * std::sin(a));
    in.sample.cos = clip16(r * std::cos(a));
    const auto c = ref::correct(in.sample, cfg);
    if (ref::cordic_vector(c.sin, c.cos).phase == phase) return in;
  }
  std::printf("no input with phase %u\n", phase);
  std::exit(2);
}

ref::Input at(double periods, double amp, const ref::Config& cfg) {
  ref::Input in;
  in.valid = true;
  in.cfg = cfg;
  in.sample.sin = clip16(amp * std::sin(2 * kPi * periods));
  in.sample.cos = clip16(amp * std::cos(2 * kPi * periods));
  return in;
}

}  // namespace

int main(int argc, char** argv) {
  std::uint64_t seed = 1;
  if (const char* s = std::getenv("NF_SEED"); s != nullptr && *s != '\0') seed = std::strtoull(s, nullptr, 0);
  const std::uint64_t samples = argc > 1 ? std::strtoull(argv[1], nullptr, 0) : 1000000;
  std::printf("hls_csim_encoder_interp: seed %llu (rerun: NF_SEED=%llu), %llu random samples\n",
              static_cast<unsigned long long>(seed), static_cast<unsigned long long>(seed),
              static_cast<unsigned long long>(samples));
  Checker c;
  nf::tb::Rng rng(seed);
  ref::Config cfg;
  cfg.amp_min = 2000;
  cfg.amp_max = 40000;

  // Octant boundaries and their neighbours at three radii.
  for (const int r : {3277, 20000, 32767}) {
    for (int o = 0; o < 8; ++o) {
      const double a = 2 * kPi * o / 8;
      for (int ds = -1; ds <= 1; ++ds) {
        for (int dc = -1; dc <= 1; ++dc) {
          ref::Input in;
          in.valid = true;
          in.cfg = cfg;
          in.sample.sin = clip16(std::lround(r * std::sin(a)) + ds);
          in.sample.cos = clip16(std::lround(r * std::cos(a)) + dc);
          c.step(in);
        }
      }
    }
  }
  // Turns both ways, a reversal, overspeed, index marks, clears.
  double angle = 0;
  for (int i = 0; i < 2000; ++i) {
    ref::Input in = at(angle += (i < 1000 ? 0.013 : -0.017), 25000, cfg);
    in.sample.index = (i % 300) < 3;
    in.clear = (i % 450) == 0;
    c.step(in);
  }
  // Steps of exactly +-16384 (legal) and +-16385 (overspeed), with a clear between.
  ref::Config neutral = cfg;
  for (const int step : {16384, -16384, 16385, -16385}) {
    ref::Input clear;
    clear.cfg = neutral;
    clear.clear = true;
    c.step(clear);
    std::uint16_t p = 1000;
    for (int i = 0; i < 6; ++i, p = static_cast<std::uint16_t>(p + step)) c.step(with_phase(p, 25000, neutral));
  }
  for (int i = 0; i < 20; ++i) c.step(at(angle += 0.3, 25000, cfg));  // overspeed
  for (int i = 0; i < 20; ++i) c.step(at(angle += 0.01, 1000, cfg));  // signal loss
  ref::Input clr;
  clr.cfg = cfg;
  clr.clear = true;
  clr.stat_clear = true;
  c.step(clr);
  // Configuration extremes.
  for (const auto& s : {std::array<int, 5>{32767, -32768, 65535, 65535, 32767},
                        {-32768, 32767, 0, 1, -32768},
                        {1500, -800, 17000, 15800, -1715}}) {
    ref::Config x = cfg;
    x.sin_offset = static_cast<std::int16_t>(s[0]);
    x.cos_offset = static_cast<std::int16_t>(s[1]);
    x.sin_gain = static_cast<std::uint16_t>(s[2]);
    x.cos_gain = static_cast<std::uint16_t>(s[3]);
    x.quad = static_cast<std::int16_t>(s[4]);
    for (int i = 0; i < 300; ++i) c.step(at(angle += 0.011, 30000, x));
  }
  // Random: configurations, trajectories, raw words, gaps, clears.
  double speed = 0;
  for (std::uint64_t n = 0; n < samples; ++n) {
    if (n % 2000 == 0) {
      cfg.sin_offset = static_cast<std::int16_t>(rng.range(-32768, 32767) / (rng.chance(0.9) ? 16 : 1));
      cfg.cos_offset = static_cast<std::int16_t>(rng.range(-32768, 32767) / (rng.chance(0.9) ? 16 : 1));
      cfg.sin_gain = static_cast<std::uint16_t>(rng.chance(0.9) ? rng.range(14000, 19000) : rng.range(0, 65535));
      cfg.cos_gain = static_cast<std::uint16_t>(rng.chance(0.9) ? rng.range(14000, 19000) : rng.range(0, 65535));
      cfg.quad = static_cast<std::int16_t>(rng.chance(0.9) ? rng.range(-2000, 2000) : rng.range(-32768, 32767));
      cfg.amp_min = static_cast<std::uint16_t>(rng.range(0, 6000));
      cfg.amp_max = static_cast<std::uint16_t>(rng.range(20000, 65535));
      speed = (rng.uniform() - 0.5) * 0.55;
    }
    ref::Input in;
    if (rng.chance(0.05)) {
      in.valid = true;
      in.cfg = cfg;
      in.sample.sin = static_cast<std::int16_t>(rng.range(-32768, 32767));
      in.sample.cos = static_cast<std::int16_t>(rng.range(-32768, 32767));
    } else {
      in = at(angle += speed, 2000 + rng.uniform() * 31000, cfg);
      in.valid = !rng.chance(0.1);
    }
    in.sample.index = rng.chance(0.01);
    in.clear = rng.chance(0.003);
    in.stat_clear = rng.chance(0.001);
    c.step(in);
  }
  if (c.mismatches == 0 && c.faults_seen > 0) {
    std::printf("PASS: %llu calls, kernel == refmodel on every output\n", static_cast<unsigned long long>(c.calls));
    return 0;
  }
  if (c.mismatches > 0) {
    std::printf("FAIL: %llu mismatching calls of %llu\n", static_cast<unsigned long long>(c.mismatches),
                static_cast<unsigned long long>(c.calls));
  } else {
    std::printf("FAIL: the stimulus never raised a fault\n");
  }
  return 1;
}
