// Verilator testbench of nf_encoder_interp: the RTL against the bit-accurate cycle model
// nf::ref::encoder::EncoderInterpCycle, every output compared on every clock cycle.
//
// Stimulus: directed cases (each octant boundary and zero crossing, full turns both ways, a
// direction reversal, standstill with noise, index pulses, offset/gain/quadrature settings changed
// while samples flow, amplitude faults (loss and clipping; a window in the upper half), overspeed,
// clears, a spin through the 32-bit position wrap), then the randomised part: --samples N (default
// 10^6) samples of random trajectories, amplitudes, noise, configurations, gaps, clears, index
// marks and raw random words, from the seed (--seed or NF_SEED, printed at start).
// The block takes a sample at most every Traits::kMinInterval clocks: the directed cases space
// their samples so (sample() idles until the block is ready again); the gaps-and-clears case and
// the randomised part also present samples while it is busy, which it must drop (s_ready_o,
// s_drop_o, and no trace of the sample on any output, checked against the model).
//
//   tb_encoder [--seed N] [--samples N] [--trace FILE.fst [--trace-from CYCLE]] [--quiet]

#include <Vnf_encoder_interp.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <sstream>
#include <string>

#include "refmodel/encoder/encoder_interp.hpp"
#include "testbench/common/options.hpp"
#include "testbench/common/rng.hpp"
#include "testbench/common/scoreboard.hpp"
#include "testbench/common/testbench.hpp"

namespace {

using nf::ref::encoder::Config;
using nf::ref::encoder::EncoderInterpCycle;
using nf::ref::encoder::Input;
using nf::ref::encoder::Result;
using nf::ref::encoder::Traits;

constexpr double kPi = 3.14159265358979323846;

std::int64_t sext(std::uint64_t v, int bits) {
  const std::uint64_t m = (std::uint64_t{1} << bits) - 1;
  const std::uint64_t sign = std::uint64_t{1} << (bits - 1);
  return static_cast<std::int64_t>(((v & m) ^ sign) - sign);
}

std::int16_t clip16(double v) {
  const double r = std::nearbyint(v);
  return static_cast<std::int16_t>(r > 32767 ? 32767 : (r < -32768 ? -32768 : r));
}

std::string describe(const Input& in) {
  std::ostringstream os;
  os << "valid " << in.valid << " sin " << in.sample.sin << " cos " << in.sample.cos << " index " << in.sample.index
     << " | offsets " << in.cfg.sin_offset << "/" << in.cfg.cos_offset << " gains " << in.cfg.sin_gain << "/"
     << in.cfg.cos_gain << " quad " << in.cfg.quad << " window [" << in.cfg.amp_min << ", " << in.cfg.amp_max
     << "] clear " << in.clear << " stat_clear " << in.stat_clear;
  return os.str();
}

class EncoderBench {
 public:
  EncoderBench(const nf::tb::Options& opt, int argc, char** argv)
      : opt_(opt), tb_(opt, argc, argv), sb_("nf_encoder_interp", opt.inject_mismatch), rng_(opt.seed) {
    for (const char* p : {"octant_boundary",
                          "fold_left_half_plane",
                          "wrap_phase",
                          "position_wrap_32bit",
                          "reverse_direction",
                          "index_latched",
                          "index_seen_cleared",
                          "fault_amplitude_low",
                          "fault_amplitude_high",
                          "fault_amplitude_cleared",
                          "fault_overspeed",
                          "fault_overspeed_cleared",
                          "step_exactly_quarter_period",
                          "event_wins_over_clear",
                          "saturated_correction",
                          "quad_correction",
                          "config_change_in_flight",
                          "valid_gap",
                          "stat_clear",
                          "back_to_back_samples",
                          "sample_dropped_while_busy",
                          "sample_at_min_interval"}) {
      sb_.declare(p);
    }
    tb_.reset();
    model_.reset();
  }

  // One clock: drive `in`, let DUT and model take the edge, compare every output.
  void cycle(const Input& in) {
    auto& d = tb_.dut();
    d.s_valid_i = in.valid;
    d.s_sin_i = static_cast<std::uint16_t>(in.sample.sin);
    d.s_cos_i = static_cast<std::uint16_t>(in.sample.cos);
    d.s_index_i = in.sample.index;
    d.cfg_sin_offset_i = static_cast<std::uint16_t>(in.cfg.sin_offset);
    d.cfg_cos_offset_i = static_cast<std::uint16_t>(in.cfg.cos_offset);
    d.cfg_sin_gain_i = in.cfg.sin_gain;
    d.cfg_cos_gain_i = in.cfg.cos_gain;
    d.cfg_quad_i = static_cast<std::uint16_t>(in.cfg.quad);
    d.cfg_amp_min_i = in.cfg.amp_min;
    d.cfg_amp_max_i = in.cfg.amp_max;
    d.clear_i = in.clear;
    d.stat_clear_i = in.stat_clear;
    history_[tb_.cycle() % history_.size()] = in;
    tb_.tick();
    const Result p = model_.tick(in);
    const std::uint64_t cyc = tb_.cycle() - 1;
    const auto& o = p.out;
    const auto& s = p.stats;
    const bool ok = sb_.check(cyc, outputs_, [&] { return inputs_report(cyc); },
                              {{"s_ready_o", d.s_ready_o, p.ready},
                               {"s_drop_o", d.s_drop_o, p.dropped},
                               {"m_valid_o", d.m_valid_o, o.valid},
                               {"m_phase_o", d.m_phase_o, o.phase},
                               {"m_position_o", sext(d.m_position_o, 32), o.position},
                               {"m_magnitude_o", d.m_magnitude_o, o.magnitude},
                               {"m_index_position_o", sext(d.m_index_position_o, 32), o.index_position},
                               {"m_index_seen_o", d.m_index_seen_o, o.index_seen},
                               {"fault_amplitude_o", d.fault_amplitude_o, o.fault_amplitude},
                               {"fault_overspeed_o", d.fault_overspeed_o, o.fault_overspeed},
                               {"stat_sin_min_o", sext(d.stat_sin_min_o, 17), s.sin.min},
                               {"stat_sin_max_o", sext(d.stat_sin_max_o, 17), s.sin.max},
                               {"stat_cos_min_o", sext(d.stat_cos_min_o, 17), s.cos.min},
                               {"stat_cos_max_o", sext(d.stat_cos_max_o, 17), s.cos.max},
                               {"stat_sum_min_o", sext(d.stat_sum_min_o, 18), s.sum.min},
                               {"stat_sum_max_o", sext(d.stat_sum_max_o, 18), s.sum.max},
                               {"stat_diff_min_o", sext(d.stat_diff_min_o, 18), s.diff.min},
                               {"stat_diff_max_o", sext(d.stat_diff_max_o, 18), s.diff.max}});
    if (!ok && first_fail_ == 0) first_fail_ = cyc + 1;
    observe(in, p);
    prev_ = p;
    prev_in_ = in;
    if (o.valid) ++outputs_;
  }

  // One sample with the current configuration (and optional clear flags), then idle clocks until
  // the block takes the next one.
  void sample(std::int16_t sin, std::int16_t cos, bool index = false, bool clear = false) {
    Input in;
    in.valid = true;
    in.sample = {sin, cos, index};
    in.cfg = cfg_;
    in.clear = clear;
    cycle(in);
    idle(Traits::kMinInterval - 1);
  }
  void sample_at(double angle_periods, double amplitude, bool index = false, double noise = 0) {
    const double a = 2 * kPi * angle_periods;
    sample(clip16(amplitude * std::sin(a) + noise * gauss()), clip16(amplitude * std::cos(a) + noise * gauss()), index);
  }
  void idle(int n, bool clear = false, bool stat_clear = false) {
    for (int i = 0; i < n; ++i) {
      Input in;
      in.cfg = cfg_;
      in.clear = clear;
      in.stat_clear = stat_clear;
      cycle(in);
    }
  }
  void drain() { idle(Traits::kLatency + 2); }

  Config& cfg() { return cfg_; }
  nf::tb::Rng& rng() { return rng_; }
  double gauss() {  // Box-Muller on the testbench's own generator (stable across platforms)
    const double u1 = 1.0 - rng_.uniform();
    const double u2 = rng_.uniform();
    return std::sqrt(-2 * std::log(u1)) * std::cos(2 * kPi * u2);
  }

  bool failed() const { return !sb_.ok(); }
  int finish() {
    std::cout << "tb_encoder: " << tb_.cycle() << " cycles, " << outputs_ << " output samples, "
              << static_cast<std::uint64_t>(tb_.cycles_per_second()) << " simulated cycles/s (DUT + model + checks)\n";
    return sb_.verdict(std::cout);
  }
  const nf::tb::Options& options() const { return opt_; }

 private:
  std::string inputs_report(std::uint64_t cyc) const {
    std::ostringstream os;
    os << "this cycle: " << describe(history_[cyc % history_.size()]);
    if (cyc >= static_cast<std::uint64_t>(Traits::kLatency - 1)) {
      const std::uint64_t at = cyc - static_cast<std::uint64_t>(Traits::kLatency - 1);
      os << "\n          sample at the outputs entered at cycle " << at << ": "
         << describe(history_[at % history_.size()]);
    }
    return os.str();
  }

  // Coverage, from the model's view (which the DUT matched, or the check above failed).
  void observe(const Input& in, const Result& p) {
    const auto& o = p.out;
    ++since_taken_;
    if (in.valid) {
      const auto c = nf::ref::encoder::correct(in.sample, in.cfg);
      const bool boundary = c.sin == 0 || c.cos == 0 || c.sin == c.cos || c.sin == -c.cos;
      sb_.cover("octant_boundary", boundary && (c.sin != 0 || c.cos != 0));
      sb_.cover("fold_left_half_plane", c.cos < 0);
      sb_.cover("saturated_correction", c.sin_g == 65535 || c.sin_g == -65536 || c.cos_g == 65535 || c.cos_g == -65536);
      sb_.cover("quad_correction", in.cfg.quad != 0 && c.cos != c.cos_g);
      sb_.cover("back_to_back_samples", prev_in_.valid);
      sb_.cover("sample_dropped_while_busy", p.dropped);
      if (!p.dropped) {
        sb_.cover("sample_at_min_interval", since_taken_ == Traits::kMinInterval);
        since_taken_ = 0;
      }
    } else {
      sb_.cover("valid_gap", prev_in_.valid);
    }
    // Between consecutive samples taken (and consecutive outputs): the block takes one at most
    // every kMinInterval clocks.
    if (in.valid && !p.dropped) {
      if (have_taken_ && in.cfg.sin_gain != last_taken_.cfg.sin_gain) sb_.cover("config_change_in_flight");
      last_taken_ = in;
      have_taken_ = true;
    }
    if (o.valid && have_last_out_) {
      const nf::ref::encoder::Output& last = last_out_;
      const auto step = static_cast<std::int16_t>(static_cast<std::uint16_t>(o.phase - last.phase));
      sb_.cover("step_exactly_quarter_period", step == 16384 || step == -16384);
      sb_.cover("wrap_phase", (o.phase < 0x4000 && last.phase >= 0xC000) || (last.phase < 0x4000 && o.phase >= 0xC000));
      if (step != 0) {
        const int dir = step > 0 ? 1 : -1;
        sb_.cover("reverse_direction", last_dir_ != 0 && dir != last_dir_ && std::abs(step) > 100);
        if (std::abs(step) > 100) last_dir_ = dir;
      }
      sb_.cover("position_wrap_32bit",
                (o.position < 0) != (last.position < 0) &&
                    std::abs(static_cast<std::int64_t>(o.position) - last.position) > (1LL << 31));
    }
    sb_.cover("index_latched", o.index_seen && !prev_.out.index_seen);
    sb_.cover("index_seen_cleared", !o.index_seen && prev_.out.index_seen);
    if (o.fault_amplitude && !prev_.out.fault_amplitude) {
      sb_.cover(o.magnitude < in.cfg.amp_min ? "fault_amplitude_low" : "fault_amplitude_high");
    }
    sb_.cover("fault_amplitude_cleared", !o.fault_amplitude && prev_.out.fault_amplitude);
    sb_.cover("fault_overspeed", o.fault_overspeed && !prev_.out.fault_overspeed);
    sb_.cover("fault_overspeed_cleared", !o.fault_overspeed && prev_.out.fault_overspeed);
    sb_.cover("event_wins_over_clear",
              in.clear && (o.fault_overspeed || o.fault_amplitude || o.index_seen) &&
                  (prev_.out.fault_overspeed || prev_.out.fault_amplitude || prev_.out.index_seen));
    sb_.cover("stat_clear", in.stat_clear);
    if (o.valid) {
      last_out_ = o;
      have_last_out_ = true;
    }
  }

  nf::tb::Options opt_;
  nf::tb::Testbench<Vnf_encoder_interp> tb_;
  nf::tb::Scoreboard sb_;
  EncoderInterpCycle model_;
  nf::tb::Rng rng_;
  Config cfg_;
  std::array<Input, 64> history_{};
  Result prev_;
  Input prev_in_;
  int last_dir_ = 0;
  int since_taken_ = 0;  // clocks since the model took a sample (this one included)
  Input last_taken_;     // the last sample the model took
  bool have_taken_ = false;
  nf::ref::encoder::Output last_out_;  // the last output sample
  bool have_last_out_ = false;
  std::uint64_t outputs_ = 0;
  std::uint64_t first_fail_ = 0;
};

Config neutral() {
  Config c;
  c.amp_min = 2000;
  c.amp_max = 40000;
  return c;
}

// ---- Directed cases ------------------------------------------------------------------------

// An integer input of magnitude ~r whose phase (neutral configuration) is exactly `phase`.
std::array<std::int16_t, 2> with_phase(std::uint16_t phase, double r) {
  for (int k = 0; k < 4000; ++k) {
    const double a = 2 * kPi * (phase + (k % 2 == 0 ? 1 : -1) * (k / 2) * 0.05) / 65536.0;
    const std::int16_t s = clip16(r * std::sin(a)), c = clip16(r * std::cos(a));
    if (nf::ref::encoder::cordic_vector(s, c).phase == phase) return {s, c};
  }
  std::cerr << "tb_encoder: no input with phase " << phase << "\n";
  std::exit(2);
}

void octant_boundaries(EncoderBench& b) {
  b.cfg() = neutral();
  for (const int r : {3277, 20000, 32767}) {
    for (int k = 0; k < 8; ++k) {
      // The boundary point (axis or diagonal) and its integer neighbours one LSB off the line.
      const double a = 2 * kPi * k / 8;
      const auto s = static_cast<int>(std::lround(r * std::sin(a)));
      const auto c = static_cast<int>(std::lround(r * std::cos(a)));
      for (int ds = -1; ds <= 1; ++ds) {
        for (int dc = -1; dc <= 1; ++dc) {
          b.sample(clip16(s + ds), clip16(c + dc));
        }
      }
    }
  }
  b.drain();
}

void zero_crossings_and_turns(EncoderBench& b) {
  b.cfg() = neutral();
  // Three full periods forward and three back at ~1/200 period per sample, through every
  // zero crossing of both channels.
  double angle = 0.0;
  for (int i = 0; i < 600; ++i) b.sample_at(angle += 1.0 / 200, 25000);
  for (int i = 0; i < 600; ++i) b.sample_at(angle -= 1.0 / 200, 25000);
  // Exact zero crossings: sin or cos exactly 0 with both signs of the other.
  for (const auto& p :
       {std::array<int, 2>{0, 25000}, {0, -25000}, {25000, 0}, {-25000, 0}, {1, -25000}, {-1, -25000}}) {
    b.sample(static_cast<std::int16_t>(p[0]), static_cast<std::int16_t>(p[1]));
  }
  b.drain();
}

void reversal(EncoderBench& b) {
  b.cfg() = neutral();
  double angle = 0.37, speed = 0.11;  // periods per sample
  for (int i = 0; i < 400; ++i) {
    if (i == 200) speed = -speed;  // abrupt reversal
    if (i > 300) speed *= 0.97;    // and a slowing
    b.sample_at(angle += speed, 24000);
  }
  b.drain();
}

void standstill_with_noise(EncoderBench& b) {
  b.cfg() = neutral();
  for (const double a : {0.0, 0.125, 0.5, 0.999}) {  // on a boundary: the phase jitters across it
    for (int i = 0; i < 500; ++i) b.sample_at(a, 20000, false, 3.0);
  }
  b.drain();
}

void index_pulses(EncoderBench& b) {
  b.cfg() = neutral();
  double angle = 0;
  for (int turn = 0; turn < 3; ++turn) {
    for (int i = 0; i < 400; ++i) {
      const bool mark = (i >= 100 && i < 104);  // a mark four samples wide once per "turn"
      b.sample_at(angle += 0.01, 22000, mark);
    }
    b.idle(2, true);  // clear index_seen (and nothing else pending)
  }
  // Index on the very first sample after a gap, and held high through a clear.
  b.idle(5);
  b.sample_at(angle, 22000, true);
  b.sample_at(angle, 22000, true, 0);
  b.idle(Traits::kLatency - 1, true);
  b.drain();
}

void offset_gain_settings(EncoderBench& b) {
  double angle = 0;
  const std::array<std::array<int, 5>, 7> settings = {{
      {0, 0, 16384, 16384, 0},
      {1500, -800, 17000, 15800, 0},
      {-2000, 2500, 16000, 17400, 1700},     // quad +5 %
      {0, 0, 16384, 16384, -1715},           // -tan(3 deg)
      {32767, -32768, 65535, 65535, 32767},  // extremes: saturation
      {-32768, 32767, 0, 1, -32768},
      {300, 300, 32768, 8192, 12000},
  }};
  for (std::size_t k = 0; k < settings.size(); ++k) {
    const auto& s = settings[k];
    b.cfg() = neutral();
    b.cfg().sin_offset = static_cast<std::int16_t>(s[0]);
    b.cfg().cos_offset = static_cast<std::int16_t>(s[1]);
    b.cfg().sin_gain = static_cast<std::uint16_t>(s[2]);
    b.cfg().cos_gain = static_cast<std::uint16_t>(s[3]);
    b.cfg().quad = static_cast<std::int16_t>(s[4]);
    // Changed while samples flow: samples in flight keep the configuration they entered with.
    for (int i = 0; i < 300; ++i) b.sample_at(angle += 0.013, 23000 + 300.0 * static_cast<double>(k));
  }
  // Every configuration input changing every sample.
  for (int i = 0; i < 200; ++i) {
    auto& c = b.cfg();
    c.sin_offset = static_cast<std::int16_t>(b.rng().range(-3000, 3000));
    c.cos_offset = static_cast<std::int16_t>(b.rng().range(-3000, 3000));
    c.sin_gain = static_cast<std::uint16_t>(b.rng().range(12000, 20000));
    c.cos_gain = static_cast<std::uint16_t>(b.rng().range(12000, 20000));
    c.quad = static_cast<std::int16_t>(b.rng().range(-3000, 3000));
    c.amp_min = static_cast<std::uint16_t>(b.rng().range(0, 20000));
    c.amp_max = static_cast<std::uint16_t>(b.rng().range(15000, 65535));
    b.sample_at(angle += 0.02, 25000);
  }
  b.cfg() = neutral();
  b.drain();
}

void amplitude_faults(EncoderBench& b) {
  b.cfg() = neutral();  // window [2000, 40000]
  double angle = 0;
  for (int i = 0; i < 100; ++i) b.sample_at(angle += 0.01, 20000);
  for (int i = 0; i < 50; ++i) b.sample_at(angle += 0.01, 1500);  // signal loss
  for (int i = 0; i < 50; ++i) b.sample_at(angle += 0.01, 20000);
  b.idle(1, true);  // clear
  for (int i = 0; i < 50; ++i) b.sample_at(angle += 0.01, 20000);
  b.cfg().sin_gain = b.cfg().cos_gain = 40000;  // clipping: magnitude ~48800
  for (int i = 0; i < 50; ++i) b.sample_at(angle += 0.01, 20000);
  b.cfg() = neutral();
  for (int i = 0; i < 30; ++i) b.sample_at(angle += 0.01, 20000);
  b.idle(Traits::kLatency + 1);
  b.idle(1, true);
  // A window edge: magnitude exactly amp_min and amp_max are inside.
  b.cfg().amp_min = 20000;
  b.cfg().amp_max = 20000;
  for (int i = 0; i < 64; ++i) b.sample_at(angle += 1.0 / 64, 20000);
  b.cfg() = neutral();
  b.drain();
  b.idle(1, true);
  // A window in the upper half (cfg_amp_min_i bit 15, which the other windows leave at 0): the
  // clipped magnitude (~48800) inside [40960, 65535], the neutral one (20000) below it.
  b.cfg().amp_min = 40960;
  b.cfg().amp_max = 65535;
  b.cfg().sin_gain = b.cfg().cos_gain = 40000;
  for (int i = 0; i < 30; ++i) b.sample_at(angle += 0.01, 20000);
  b.cfg().sin_gain = b.cfg().cos_gain = neutral().sin_gain;
  for (int i = 0; i < 30; ++i) b.sample_at(angle += 0.01, 20000);
  b.cfg() = neutral();
  b.drain();
  b.idle(1, true);
}

void overspeed(EncoderBench& b) {
  b.cfg() = neutral();
  double angle = 0;
  for (int i = 0; i < 50; ++i) b.sample_at(angle += 0.24, 25000);  // fast but legal
  b.sample_at(angle += 0.26, 25000);                               // one step above a quarter period
  for (int i = 0; i < 30; ++i) b.sample_at(angle += 0.01, 25000);
  // Clear in the same clock as a new overspeed: the event wins.
  b.idle(Traits::kLatency);
  b.sample_at(angle += 0.3, 25000);
  b.idle(Traits::kLatency - 1);
  b.idle(1, true);
  b.idle(3, true);
  // Exactly a quarter period (16384) either way is legal, 16385 is not.
  for (const int step : {16384, -16384, 16385, -16385}) {
    std::uint16_t p = 1000;
    for (int i = 0; i < 6; ++i, p = static_cast<std::uint16_t>(p + step)) {
      const auto s = with_phase(p, 25000);
      b.sample(s[0], s[1]);
    }
    b.drain();
    b.idle(1, true);
  }
}

void clears_and_gaps(EncoderBench& b) {
  b.cfg() = neutral();
  double angle = 0;
  for (int i = 0; i < 2000; ++i) {
    const bool valid = b.rng().chance(0.6);
    Input in;
    in.valid = valid;
    in.cfg = b.cfg();
    in.clear = b.rng().chance(0.05);
    in.stat_clear = b.rng().chance(0.02);
    angle += valid ? 0.2 * (b.rng().uniform() - 0.3) : 0.0;
    const double amp = b.rng().chance(0.1) ? 1000.0 : 21000.0;
    in.sample.sin = clip16(amp * std::sin(2 * kPi * angle));
    in.sample.cos = clip16(amp * std::cos(2 * kPi * angle));
    in.sample.index = b.rng().chance(0.05);
    b.cycle(in);
  }
  b.drain();
}

// 2^32 counts = 65536 periods: at just under a quarter period per sample, 262 k samples.
// With an index mark every 25000 samples: positions latched on both sides of the sign change
// (m_index_position_o's bit 31 both ways).
void spin_through_position_wrap(EncoderBench& b) {
  b.cfg() = neutral();
  double angle = 0;
  for (int i = 0; i < 275000; ++i) b.sample_at(angle += 0.2495, 25000, i % 25000 == 12500);
  b.drain();
}

// ---- Randomised part ---------------------------------------------------------------------

void randomised(EncoderBench& b, std::uint64_t samples) {
  nf::tb::Rng& r = b.rng();
  double angle = r.uniform(), speed = 0, amp = 20000, noise = 2;
  std::uint64_t done = 0;
  while (done < samples) {
    // A segment: new trajectory parameters, maybe a new configuration.
    const std::uint64_t len = static_cast<std::uint64_t>(r.range(50, 5000));
    const int kind = static_cast<int>(r.range(0, 9));
    const double accel = (r.uniform() - 0.5) * 1e-3;
    speed = (kind == 0) ? 0.0 : (r.uniform() - 0.5) * 0.5 * (r.chance(0.2) ? 1.1 : 0.5);
    amp = r.chance(0.1) ? r.uniform() * 4000 : 3000 + r.uniform() * 30000;
    noise = r.chance(0.5) ? r.uniform() * 5 : 0;
    const double gap = r.chance(0.3) ? r.uniform() * 0.5 : 0.0;
    Config& c = b.cfg();
    if (r.chance(0.5)) {
      c.sin_offset = static_cast<std::int16_t>(r.chance(0.1) ? r.range(-32768, 32767) : r.range(-2500, 2500));
      c.cos_offset = static_cast<std::int16_t>(r.chance(0.1) ? r.range(-32768, 32767) : r.range(-2500, 2500));
      c.sin_gain = static_cast<std::uint16_t>(r.chance(0.1) ? r.range(0, 65535) : r.range(14000, 19000));
      c.cos_gain = static_cast<std::uint16_t>(r.chance(0.1) ? r.range(0, 65535) : r.range(14000, 19000));
      c.quad = static_cast<std::int16_t>(r.chance(0.1) ? r.range(-32768, 32767) : r.range(-2000, 2000));
      c.amp_min = static_cast<std::uint16_t>(r.range(0, 6000));
      c.amp_max = static_cast<std::uint16_t>(r.range(20000, 65535));
    }
    for (std::uint64_t i = 0; i < len && done < samples; ++i) {
      Input in;
      in.cfg = c;
      in.clear = r.chance(0.002);
      in.stat_clear = r.chance(0.001);
      in.valid = !(gap > 0 && r.chance(gap));
      if (in.valid) {
        speed += accel * r.uniform();
        angle += speed;
        if (kind == 9) {  // raw random words
          in.sample.sin = static_cast<std::int16_t>(r.range(-32768, 32767));
          in.sample.cos = static_cast<std::int16_t>(r.range(-32768, 32767));
        } else {
          in.sample.sin = clip16(amp * std::sin(2 * kPi * angle) + noise * b.gauss());
          in.sample.cos = clip16(amp * std::cos(2 * kPi * angle) + noise * b.gauss());
        }
        in.sample.index = std::fmod(std::fabs(angle), 16.0) < 0.05 || r.chance(0.001);
        ++done;
      }
      b.cycle(in);
      // Mostly at or above the block's rate (the ADC's is 68 clocks), sometimes faster: dropped.
      if (in.valid) {
        const int rest = Traits::kMinInterval - 1;
        b.idle(r.chance(0.05) ? static_cast<int>(r.range(0, rest - 1))
                              : rest + (r.chance(0.3) ? static_cast<int>(r.range(0, 60)) : 0));
      }
    }
    if (b.failed()) break;  // the first mismatch is kept; no need to run on
  }
  b.drain();
}

}  // namespace

int main(int argc, char** argv) {
  const nf::tb::Options opt = nf::tb::parse_options(argc, argv, "tb_encoder");
  EncoderBench b(opt, argc, argv);
  octant_boundaries(b);
  zero_crossings_and_turns(b);
  reversal(b);
  standstill_with_noise(b);
  index_pulses(b);
  offset_gain_settings(b);
  amplitude_faults(b);
  overspeed(b);
  clears_and_gaps(b);
  spin_through_position_wrap(b);
  const std::uint64_t samples = opt.samples != 0 ? opt.samples : 1'000'000;
  randomised(b, samples);
  return b.finish();
}
