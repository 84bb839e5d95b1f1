// C-simulation test of the pwm HLS kernel: every call (one clock edge) against the refmodel
// nf::ref::pwm::PwmCycle, every output, bit for bit, on directed stimulus (steady duties at
// 20 kHz, the clamp and -32768, small tops, fault pulses and clears, enable toggles, watchdog trips)
// and random stimulus. Exit status 0 means the kernel matched and the stimulus reached every
// feature (the Vitis HLS csim convention; run_hls.tcl runs this same file).
// Seed: NF_SEED or 1; random clocks: argv[1] or 4 x 10^6.

#include <cstdint>
#include <cstdio>
#include <cstdlib>

#include "pwm.hpp"
#include "refmodel/motor/pwm.hpp"
#include "testbench/common/rng.hpp"

namespace {

namespace ref = nf::ref::pwm;
namespace k = nf::hls::pwm;

struct Checker {
  ref::PwmCycle model;
  std::uint64_t calls = 0, mismatches = 0;
  std::uint64_t faults = 0, trips = 0, switching = 0;
  ref::Output last;

  void step(const ref::Input& in) {
    ++calls;
    k::Gates g{};
    pwm(k::Config{in.top, in.deadtime, in.watchdog}, in.duty, in.duty_valid, in.enable, in.fault_n, in.fault_clear, g);
    const ref::Output r = model.tick(in);
    const bool got[] = {g.ah, g.al, g.bh, g.bl, g.fault_latched, g.period_start, g.watchdog};
    const bool want[] = {r.ah, r.al, r.bh, r.bl, r.fault_latched, r.period_start, r.watchdog};
    static const char* const names[] = {"ah", "al", "bh", "bl", "fault_latched", "period_start", "watchdog"};
    bool ok = true;
    for (int i = 0; i < 7; ++i) ok = ok && got[i] == want[i];
    faults += r.fault_latched && !last.fault_latched;
    trips += r.watchdog && !last.watchdog;
    switching += r.ah && !last.ah;
    last = r;
    if (!ok && mismatches++ == 0) {
      std::printf(
          "FAIL: first mismatch at call %llu: top %u deadtime %u watchdog %u duty %d valid %d enable %d "
          "fault_n %d clear %d\n",
          static_cast<unsigned long long>(calls), in.top, in.deadtime, in.watchdog, in.duty, in.duty_valid, in.enable,
          in.fault_n, in.fault_clear);
      for (int i = 0; i < 7; ++i) {
        std::printf("  %c %-14s kernel %d  refmodel %d\n", got[i] == want[i] ? ' ' : '*', names[i], got[i], want[i]);
      }
    }
  }
};

ref::Input base(std::uint16_t top, std::uint8_t dead, std::int16_t duty) {
  ref::Input in;
  in.top = top;
  in.deadtime = dead;
  in.duty = duty;
  in.enable = true;
  return in;
}

}  // namespace

int main(int argc, char** argv) {
  std::uint64_t seed = 1;
  if (const char* s = std::getenv("NF_SEED"); s != nullptr && *s != '\0') seed = std::strtoull(s, nullptr, 0);
  const std::uint64_t clocks = argc > 1 ? std::strtoull(argv[1], nullptr, 0) : 4000000;
  std::printf("hls_csim_pwm: seed %llu (rerun: NF_SEED=%llu), %llu random clocks\n",
              static_cast<unsigned long long>(seed), static_cast<unsigned long long>(seed),
              static_cast<unsigned long long>(clocks));
  Checker c;
  nf::tb::Rng rng(seed);

  // Steady duties at 20 kHz, written once per period.
  for (const int d : {0, 1, -1, 25, 26, 1250, -2475, 2499, 2500, 2600, 32767, -32768}) {
    ref::Input in = base(ref::Traits::kDefaultTop, 50, static_cast<std::int16_t>(d));
    for (int i = 0; i < 3 * 5000; ++i) {
      in.duty_valid = c.last.period_start;
      c.step(in);
    }
  }
  // Small tops, every duty, a few dead times.
  for (int top = 0; top <= 6; ++top) {
    for (const int dead : {0, 1, 3}) {
      for (int d = -top - 1; d <= top + 1; ++d) {
        ref::Input in =
            base(static_cast<std::uint16_t>(top), static_cast<std::uint8_t>(dead), static_cast<std::int16_t>(d));
        in.duty_valid = true;
        for (int i = 0; i < 30; ++i) c.step(in);
      }
    }
  }
  // Fault pulses, clears with the line low and high, enable toggles.
  {
    ref::Input in = base(100, 7, 80);
    in.duty_valid = true;
    for (int round = 0; round < 50; ++round) {
      for (int i = 0; i < 37 * round % 200 + 10; ++i) c.step(in);
      in.fault_n = false;
      c.step(in);
      in.fault_n = true;
      for (int i = 0; i < 4; ++i) c.step(in);
      in.fault_clear = true;
      c.step(in);
      in.fault_clear = false;
      for (int i = 0; i < 50; ++i) c.step(in);
      in.enable = false;
      for (int i = 0; i < round % 5 + 1; ++i) c.step(in);
      in.enable = true;
    }
  }
  // Watchdog: writes stop, it trips, a clear restarts.
  {
    ref::Input in = base(20, 2, -15);
    in.watchdog = 3;
    for (int round = 0; round < 5; ++round) {
      for (int i = 0; i < 400; ++i) {
        in.duty_valid = c.last.period_start;
        c.step(in);
      }
      in.duty_valid = false;
      for (int i = 0; i < 400; ++i) c.step(in);
      in.fault_clear = true;
      c.step(in);
      in.fault_clear = false;
    }
  }
  // Random.
  ref::Input in = base(50, 3, 0);
  for (std::uint64_t n = 0; n < clocks; ++n) {
    if (n % 20000 == 0) {
      in.top = static_cast<std::uint16_t>(rng.chance(0.8) ? rng.range(0, 200) : rng.range(200, 3000));
      in.deadtime = static_cast<std::uint8_t>(rng.chance(0.9) ? rng.range(0, 20) : rng.range(0, 255));
      in.watchdog = static_cast<std::uint8_t>(rng.chance(0.5) ? rng.range(1, 6) : 0);
    }
    if (c.last.period_start || rng.chance(0.001)) {
      in.duty =
          static_cast<std::int16_t>(rng.chance(0.05) ? rng.range(-32768, 32767) : rng.range(-in.top - 2, in.top + 2));
    }
    in.duty_valid = (c.last.period_start && rng.chance(0.9)) || rng.chance(0.0005);
    if (rng.chance(0.0005)) in.enable = !in.enable;
    in.fault_n = !rng.chance(0.0001);
    in.fault_clear = rng.chance(0.002);
    if (rng.chance(0.0002)) in.top = static_cast<std::uint16_t>(rng.range(0, 300));
    c.step(in);
  }

  if (c.mismatches == 0 && c.faults > 0 && c.trips > 0 && c.switching > 100) {
    std::printf("PASS: %llu calls, kernel == refmodel on every output (%llu faults, %llu watchdog trips)\n",
                static_cast<unsigned long long>(c.calls), static_cast<unsigned long long>(c.faults),
                static_cast<unsigned long long>(c.trips));
    return 0;
  }
  if (c.mismatches > 0) {
    std::printf("FAIL: %llu mismatching calls of %llu\n", static_cast<unsigned long long>(c.mismatches),
                static_cast<unsigned long long>(c.calls));
  } else {
    std::printf("FAIL: the stimulus missed a feature (faults %llu, trips %llu, high-side turn-ons %llu)\n",
                static_cast<unsigned long long>(c.faults), static_cast<unsigned long long>(c.trips),
                static_cast<unsigned long long>(c.switching));
  }
  return 1;
}
