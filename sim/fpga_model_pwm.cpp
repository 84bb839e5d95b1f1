// The FPGA model's PWM periods on the plant's clock, the fault sources and the watchdog (event by
// event, ref::top::Watchdog's contract).
#include "sim/fpga_model_impl.hpp"

#include <cmath>

namespace nf::sim {

bool FpgaModel::Impl::stepping_with(std::uint32_t irq_enable) const {
  return pwm_enable() || (irq_enable & reg::sys::irq_status::kPwmPeriod) != 0 || !plant.motor_at_rest();
}

// The motor at rest until `clk` (when not stepped, the plant lags behind).
void FpgaModel::Impl::sync_plant(std::uint64_t clk) {
  if (plant.motor_time_s() < seconds(clk)) plant.rest_until(seconds(clk));
}

// Idle periods on the grid up to now: counted, the watchdog counting, the legs off.
void FpgaModel::Impl::pwm_idle_catch_up() {
  if (now < pwm.next) return;
  const std::uint64_t k = (now - pwm.next) / pwm_len() + 1;
  pwm.period_count = static_cast<std::uint16_t>(pwm.period_count + k);
  pwm.wd_count = static_cast<int>(std::min<std::uint64_t>(static_cast<std::uint64_t>(pwm.wd_count) + k, 255));
  pwm.gen.run(0, pwm_top(), pwm_dead(), 0);
  pwm.next += k * pwm_len();
  pwm.have_period = false;
}

// The idle PWM watchdog's trip: the period start at which the count reaches cfg_watchdog.
std::uint64_t FpgaModel::Impl::pwm_idle_watchdog_clock() const {
  if (pwm_watchdog() == 0 || pwm.wd_tripped) return kNever;
  const int j = std::max(0, pwm_watchdog() - pwm.wd_count);
  return pwm.next + static_cast<std::uint64_t>(j) * pwm_len();
}

// Any fault source (rtl/top: fault_any, the fault bit's level).
bool FpgaModel::Impl::fault_any() const {
  const ref::encoder::Output& o = enc.tracker.output();
  return pwm.fault_latched || pwm.wd_tripped || o.fault_amplitude || o.fault_overspeed || wdog_level;
}

void FpgaModel::Impl::fault_edge() {
  ref::top::IrqInput in;
  in.edge = bit(fault_any(), reg::sys::irq_status::kFault);
  raise(irq.outputs(in).status_set);
  irq.tick(in);
}

void FpgaModel::Impl::pwm_period_start() {
  const std::uint64_t p = pwm.next;
  sync_plant(p);
  ++stats.pwm_periods;
  if (pwm_watchdog() != 0 && pwm.wd_count >= pwm_watchdog() && !pwm.wd_tripped) pwm.wd_tripped = true;
  pwm.wd_count = std::min(pwm.wd_count + 1, 255);
  const bool off = !pwm_enable() || pwm.fault_latched || pwm.wd_tripped || wdog_expired();
  pwm.have_period = true;
  pwm.start = p;
  pwm.end = p + pwm_len();
  pwm.off_from = off ? 0 : ref::pwm::PwmPeriod::kNoTurnOff;
  // The duty written before this event: taken now. (The RTL takes one written in the period
  // start's own edge a period later, docs/motor.md; the firmware writes after period_start_o.)
  pwm.run_duty = static_cast<std::int16_t>(get(Id::kPwmDuty));
  pwm.run_top = pwm_top();
  pwm.run_dead = pwm_dead();
  pwm.latched_at_start = pwm.fault_latched;
  pwm.gen_at_start = pwm.gen;
  pwm.snap = off ? nullptr : plant.snapshot();
  run_current_period();
  pwm.period_count = static_cast<std::uint16_t>(pwm.period_count + 1);
  pwm.next = pwm.end;
  raise(reg::sys::irq_status::kPwmPeriod);
}

void FpgaModel::Impl::run_current_period() {
  const BridgePeriod b =
      plant.pwm_period(pwm.gen, pwm.run_duty, pwm.run_top, pwm.run_dead, pwm.off_from, pwm.latched_at_start, timing());
  pwm.trip = b.latched ? pwm.start + static_cast<std::uint64_t>(std::ceil(b.trip_offset_s * cfg.clock_hz)) : kNever;
}

// The gates forced off from `clk` inside the period being run: integrate it again.
void FpgaModel::Impl::pwm_turn_off_at(std::uint64_t clk) {
  if (!pwm.have_period || pwm.off_from != ref::pwm::PwmPeriod::kNoTurnOff || !pwm.snap || clk >= pwm.end) return;
  plant.restore(*pwm.snap);
  pwm.gen = pwm.gen_at_start;
  pwm.off_from = static_cast<std::uint32_t>(clk - pwm.start);
  run_current_period();
}

std::uint64_t FpgaModel::Impl::wdog_clock() const {
  const std::uint32_t timeout = get(Id::kSysWdogTimeout);
  if (timeout == 0 || wdog_level) return kNever;
  return wdog_restart + clocks(static_cast<double>(wdog.expiry_us(static_cast<std::uint16_t>(timeout))) * 1e-6);
}

void FpgaModel::Impl::wdog_expire() {
  wdog_level = true;
  regs.raise(Id::kSysWdogStatus, reg::sys::wdog_status::kExpired);
  pwm_turn_off_at(now);
}

}  // namespace nf::sim
