// Turn campaign of the turntable drive (docs/motor.md, "Results"): 180 and 90 deg turns at the
// nominal plant and at every corner of a +-20 % spread of the motor's R, L, Kt, Ke, the dial's
// inertia J and its Coulomb friction (2^6 = 64 corners), judged on the true dial; then the fault
// reaction times (jam, broken encoder wire, encoder connector off, winding short, hung firmware,
// a turn that cannot settle).
//
//   motor_campaign [--markdown] [--check]
// --markdown prints the tables as docs/motor.md has them; --check exits 1 unless every turn
// settled within +-5" of its target within 3 s with no more than 0.5 deg overshoot, stayed within
// 5" through a 1 s hold, and every fault ended in its named fault within its stated time
// (CTest bench.motor.campaign).

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <functional>
#include <string>
#include <vector>

#include "sim/motor_drive.hpp"

namespace {

using nf::dsp::LoopState;
using nf::dsp::MotorFault;
using nf::sim::MotorDrive;
using nf::sim::MotorDriveSpec;
using nf::sim::TurnMetrics;

constexpr double kDeg = 3.14159265358979323846 / 180.0;
constexpr double kArcsec = kDeg / 3600.0;

struct Corner {
  std::string name;
  double f[6];  // R, L, Kt, Ke, J, Tc factors
  MotorDriveSpec spec() const {
    MotorDriveSpec s;
    s.plant.motor.resistance_ohm *= f[0];
    s.plant.motor.inductance_h *= f[1];
    s.plant.motor.torque_constant_nm_per_a *= f[2];
    s.plant.motor.back_emf_v_per_radps *= f[3];
    s.plant.mechanics.inertia_kgm2 *= f[4];
    s.plant.mechanics.coulomb_nm *= f[5];
    return s;
  }
};

std::vector<Corner> corners() {
  std::vector<Corner> c{{"nominal", {1, 1, 1, 1, 1, 1}}};
  for (int bits = 0; bits < 64; ++bits) {
    Corner k;
    for (int i = 0; i < 6; ++i) {
      k.f[i] = (bits >> i) & 1 ? 1.2 : 0.8;
      k.name += (bits >> i) & 1 ? '+' : '-';
    }
    c.push_back(k);
  }
  return c;
}

bool good(const TurnMetrics& m) {
  return m.settled && m.fault == MotorFault::kNone && m.settle_s <= 3.0 && std::abs(m.final_error_rad) <= 5 * kArcsec &&
         m.max_hold_error_rad <= 5 * kArcsec && m.overshoot_rad <= 0.5 * kDeg;
}

struct Fault {
  const char* what;
  MotorFault expected;
  MotorFault got = MotorFault::kNone;
  double detect_s = -1;     // injection to the firmware's fault
  double gates_off_s = -1;  // injection (or trip) to the last gate on
  double limit_s = 0;       // the stated bound on gates_off_s
  const char* from = "injection";
  int interrupts = 0;  // interrupts from the injection to the one that declared the fault
  bool ok() const { return got == expected && gates_off_s >= 0 && gates_off_s <= limit_s + 1e-12; }
};

// A 180 deg turn from 0, the injection at 0.5 s, stepped until the loop faults.
Fault run_fault(Fault f, const std::function<void(MotorDrive&)>& inject, const MotorDriveSpec& spec = {}) {
  MotorDrive d(spec);
  d.loop().turn_to(180 * kDeg);
  d.run_for(0.5);
  inject(d);
  const double t0 = d.time_s();
  for (int i = 0; i < 4.0 / d.period_s() && d.loop().status().state != LoopState::kFault; ++i) {
    d.step();
    ++f.interrupts;
  }
  f.got = d.loop().status().fault;
  f.detect_s = d.time_s() - d.period_s() - t0;
  d.run_for(0.05);
  const double from = d.trip_s() >= 0 ? d.trip_s() : t0;
  if (d.trip_s() >= 0) f.from = "comparator trip";
  f.gates_off_s = d.last_gate_on_s() - from;
  return f;
}

std::vector<Fault> faults() {
  std::vector<Fault> out;
  out.push_back(run_fault({"jammed dial", MotorFault::kStall, {}, -1, -1, 0.25},
                          [](MotorDrive& d) { d.plant().set_jammed(true); }));
  out.push_back(run_fault({"encoder sin wire open, turning", MotorFault::kEncoder, {}, -1, -1, 1e-3},
                          [](MotorDrive& d) { d.set_encoder_break(nf::sim::EncoderBreak::kSinOpen); }));
  out.push_back(run_fault({"winding short (R, L x 0.05)", MotorFault::kOverCurrent, {}, -1, -1, 40e-9},
                          [](MotorDrive& d) { d.plant().short_winding(0.05); }));
  // The connector off during a passive hold: the gates are off already; the fault must come at the
  // next conversion.
  {
    Fault f{"encoder connector off, holding", MotorFault::kEncoder, {}, -1, -1, 0.1e-3};
    MotorDrive d{MotorDriveSpec{}};
    nf::sim::measure_turn(d, 90 * kDeg, 5.0, 0.1);
    d.set_encoder_break(nf::sim::EncoderBreak::kBothOpen);
    const double t0 = d.time_s();
    for (int i = 0; i < 100 && d.loop().status().state != LoopState::kFault; ++i) {
      d.step();
      ++f.interrupts;
    }
    f.got = d.loop().status().fault;
    f.detect_s = d.time_s() - d.period_s() - t0;
    d.run_for(0.01);
    f.gates_off_s = std::max(0.0, d.last_gate_on_s() - t0);  // off before; the fault keeps them off
    f.from = "injection; off already";
    out.push_back(f);
  }
  // A hung firmware: nf_pwm's watchdog (4 periods) turns the gates off; the firmware reports it
  // when it runs again.
  {
    Fault f{"firmware hung (no duty writes)", MotorFault::kWatchdog, {}, -1, -1, 0};
    MotorDrive d{MotorDriveSpec{}};
    d.loop().turn_to(180 * kDeg);
    d.run_for(0.5);
    const double last_write = d.time_s() - d.period_s();
    f.limit_s = (d.spec().pwm_watchdog + 1) * d.period_s();
    d.set_firmware_halted(true);
    d.run_for(0.01);
    f.gates_off_s = d.last_gate_on_s() - last_write;
    d.set_firmware_halted(false);
    d.step();
    f.got = d.loop().status().fault;
    f.detect_s = -1;
    f.interrupts = 1;  // the first one after it runs again
    f.from = "last duty write";
    out.push_back(f);
  }
  {
    MotorDriveSpec s;
    s.loop.settle_band_rad = 0.0;
    Fault f{"cannot settle (empty band)", MotorFault::kTimeout, {}, -1, -1, 3.0};
    MotorDrive d(s);
    const TurnMetrics m = nf::sim::measure_turn(d, 180 * kDeg, 5.0, 0.0);
    f.got = m.fault;
    f.detect_s = m.elapsed_s;
    f.interrupts = static_cast<int>(std::lround(m.elapsed_s / d.period_s()));
    d.run_for(0.01);
    f.gates_off_s = d.last_gate_on_s();
    f.from = "180 deg command";
    out.push_back(f);
  }
  return out;
}

std::string fmt_time(double s) {
  char b[64];
  if (s < 0) return "-";
  if (s < 1e-6)
    std::snprintf(b, sizeof b, "%.0f ns", s * 1e9);
  else if (s < 1e-3)
    std::snprintf(b, sizeof b, "%.1f us", s * 1e6);
  else if (s < 1.0)
    std::snprintf(b, sizeof b, "%.1f ms", s * 1e3);
  else
    std::snprintf(b, sizeof b, "%.3f s", s);
  return b;
}

}  // namespace

int main(int argc, char** argv) {
  bool markdown = false, check = false;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--markdown") == 0)
      markdown = true;
    else if (std::strcmp(argv[i], "--check") == 0)
      check = true;
    else {
      std::fprintf(stderr, "usage: %s [--markdown] [--check]\n", argv[0]);
      return 2;
    }
  }
  const std::vector<Corner> cs = corners();
  struct Row {
    const Corner* c;
    TurnMetrics m[2];
  };
  std::vector<Row> rows;
  int bad = 0;
  const double turns[2] = {180.0, 90.0};
  for (const Corner& c : cs) {
    Row r{&c, {}};
    for (int k = 0; k < 2; ++k) {
      MotorDrive d(c.spec());
      r.m[k] = nf::sim::measure_turn(d, turns[k] * kDeg, 5.0, 1.0);
      bad += good(r.m[k]) ? 0 : 1;
    }
    rows.push_back(r);
  }
  if (!markdown) std::printf("motor_campaign: %zu turns\n", 2 * rows.size());
  // Summary per turn.
  std::printf(
      "\n| turn | cases | settled | settle time min / median / max | max abs final error | max abs error in 1 s hold | "
      "max overshoot | max following error | peak current |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|\n");
  for (int k = 0; k < 2; ++k) {
    std::vector<double> t;
    double err = 0, hold = 0, over = 0, amp = 0, follow = 0;
    int settled = 0;
    for (const Row& r : rows) {
      const TurnMetrics& m = r.m[k];
      settled += m.settled;
      t.push_back(m.settle_s);
      err = std::max(err, std::abs(m.final_error_rad));
      hold = std::max(hold, m.max_hold_error_rad);
      over = std::max(over, m.overshoot_rad);
      amp = std::max(amp, m.peak_current_a);
      follow = std::max(follow, m.max_following_error_rad);
    }
    std::sort(t.begin(), t.end());
    std::printf("| %.0f deg | %zu | %d | %.3f / %.3f / %.3f s | %.2f\" | %.2f\" | %.4f deg | %.1f\" | %.2f A |\n",
                turns[k], rows.size(), settled, t.front(), t[t.size() / 2], t.back(), err / kArcsec, hold / kArcsec,
                over / kDeg, follow / kArcsec, amp);
  }
  // Every corner.
  std::printf(
      "\nCorner: signs of the -20 %% / +20 %% factors on R, L, Kt, Ke, J, Tc. Errors are true dial minus target.\n\n");
  std::printf(
      "| corner | 180: settle | 180: final error | 180: overshoot | 90: settle | 90: final error | 90: overshoot |\n");
  std::printf("|---|---|---|---|---|---|---|\n");
  for (const Row& r : rows) {
    std::printf("| %s | %.3f s | %+.2f\" | %.1f\" | %.3f s | %+.2f\" | %.1f\" |%s\n", r.c->name.c_str(),
                r.m[0].settle_s, r.m[0].final_error_rad / kArcsec, r.m[0].overshoot_rad / kArcsec, r.m[1].settle_s,
                r.m[1].final_error_rad / kArcsec, r.m[1].overshoot_rad / kArcsec,
                good(r.m[0]) && good(r.m[1]) ? "" : " FAILS");
  }
  // Faults.
  const std::vector<Fault> fs = faults();
  std::printf(
      "\nFaults injected 0.5 s into a 180 deg turn (the connector during a hold). \"Declared\": the interrupt\n"
      "(20 kHz) whose update named the fault, counted from the injection. \"Gates off\": from the reference\n"
      "event to the last clock any gate was on.\n\n");
  std::printf("| fault injected | named fault | declared at | gates off after | reference | stated bound |\n");
  std::printf("|---|---|---|---|---|---|\n");
  for (const Fault& f : fs) {
    std::printf("| %s | %s | interrupt %d (%s) | %s | %s | %s |%s\n", f.what, nf::dsp::to_string(f.got), f.interrupts,
                fmt_time(f.detect_s).c_str(), fmt_time(f.gates_off_s).c_str(), f.from, fmt_time(f.limit_s).c_str(),
                f.ok() ? "" : " FAILS");
    bad += f.ok() ? 0 : 1;
  }
  if (!markdown) std::printf("\nmotor_campaign: %d failures\n", bad);
  return check && bad > 0 ? 1 : 0;
}
