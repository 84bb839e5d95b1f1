// The FPGA top at transaction level: the register file of rtl/top/regmap.json (the generated
// sim/register_file.hpp) over the blocks' behaviour (sim/fpga_model_*.cpp), advanced event by
// event (sim/fpga_model.hpp): the event loop and the interface.
#include "sim/fpga_model_impl.hpp"

#include <cmath>

namespace nf::sim {

std::uint64_t FpgaModel::Impl::next_event(Ev& ev, int& which) {
  std::uint64_t best = kNever;
  ev = Ev::kNone;
  auto consider = [&](std::uint64_t t, Ev e, int w) {
    if (t < best || (t == best && static_cast<int>(e) < static_cast<int>(ev))) {
      best = t;
      ev = e;
      which = w;
    }
  };
  if (stepping()) {
    if (pwm.next < now) pwm_idle_catch_up();
    consider(pwm.next, Ev::kPwm, 0);
    if (adc_en()) {
      if (enc.next < now) enc_catch_up();
      consider(enc.next, Ev::kAdc, 0);
    }
  } else {
    consider(pwm_idle_watchdog_clock(), Ev::kPwmWatchdog, 0);
  }
  consider(pwm.trip, Ev::kTrip, 0);
  if (next_fault < fault_times.size()) consider(clocks(fault_times[next_fault]), Ev::kFaultTime, 0);
  consider(wdog_clock(), Ev::kWdog, 0);
  for (int p = 0; p < kSensorPorts; ++p) consider(clocks(plant.next_start_s(static_cast<SensorPort>(p))), Ev::kTake, p);
  for (int p = 0; p < kPorts; ++p) consider(line_event(p), Ev::kLine, p);
  consider(tx.end, Ev::kTx, 0);
  return best;
}

void FpgaModel::Impl::process(Ev ev, int which) {
  process_event(ev, which);
  fault_edge();
}

void FpgaModel::Impl::process_event(Ev ev, int which) {
  ++stats.events;
  switch (ev) {
    case Ev::kPwm: pwm_period_start(); break;
    case Ev::kPwmWatchdog:
      pwm_idle_catch_up();
      pwm.wd_tripped = true;
      break;
    case Ev::kTrip:
      pwm.trip = kNever;
      pwm.fault_latched = true;
      break;
    case Ev::kAdc:
      enc_sample_at(enc.next);
      enc.next += enc_period();
      break;
    case Ev::kFaultTime:
      ++next_fault;
      sync_plant(now);
      enc_catch_up();
      break;
    case Ev::kWdog: wdog_expire(); break;
    case Ev::kTake: take_transmission(which); break;
    case Ev::kLine: line_deliver(which); break;
    case Ev::kTx: tx_done(); break;
    case Ev::kNone: break;
  }
}

// Advances to `deadline` or to the first clock whose events raise the line.
bool FpgaModel::Impl::wait(std::uint64_t deadline) {
  ++stats.waits;
  while (!line()) {
    Ev ev;
    int which = 0;
    const std::uint64_t t = next_event(ev, which);
    if (t > deadline) {
      now = deadline;
      return line();
    }
    now = std::max(now, t);
    // Every event of this clock before the firmware looks (a period start and the conversion
    // that comes with it, say).
    for (;;) {
      process(ev, which);
      const std::uint64_t t2 = next_event(ev, which);
      if (t2 > now) break;
    }
  }
  return true;
}

FpgaModel::FpgaModel(Plant& plant, const FpgaModelConfig& config) : impl_(std::make_unique<Impl>(plant, config)) {}
FpgaModel::~FpgaModel() = default;

std::uint16_t FpgaModel::read(std::uint16_t addr) {
  ++impl_->stats.reads;
  const std::uint16_t v = impl_->regs.read(addr);
  impl_->fault_edge();  // a read of an enc register may take a (lazy) conversion
  return v;
}
void FpgaModel::write(std::uint16_t addr, std::uint16_t value) {
  ++impl_->stats.writes;
  impl_->regs.write(addr, value);
  impl_->fault_edge();
}

bool FpgaModel::wait_for_interrupt(std::uint32_t timeout_us) {
  return impl_->wait(impl_->now + impl_->clocks(static_cast<double>(timeout_us) * 1e-6));
}

void FpgaModel::host_send(const std::string& text) {
  Impl& m = *impl_;
  Port& pt = m.ports[kHostPort];
  const double bit = m.cfg.clock_hz / m.cfg.host_baud;
  const std::uint64_t start = std::max(m.now, pt.line_free);
  if (m.get(Id::kUartBaud, kHostPort) == 0 || text.empty()) return;  // the receiver is stopped: lost
  m.queue_bytes(kHostPort, reinterpret_cast<const std::uint8_t*>(text.data()), text.size(), start, bit);
  pt.line_free = start + static_cast<std::uint64_t>(std::llround(10.0 * bit * static_cast<double>(text.size())));
}

const std::string& FpgaModel::host_received() const { return impl_->host_rx; }
std::string FpgaModel::take_host_received() {
  std::string s;
  s.swap(impl_->host_rx);
  return s;
}
bool FpgaModel::tx_idle() const { return !impl_->tx.busy && impl_->tx.fifo.empty(); }
bool FpgaModel::irq_line() const { return impl_->line(); }
std::uint64_t FpgaModel::clock() const { return impl_->now; }
double FpgaModel::time_s() const { return impl_->seconds(impl_->now); }
Plant& FpgaModel::plant() { return impl_->plant; }
const FpgaModelStats& FpgaModel::stats() const { return impl_->stats; }

}  // namespace nf::sim
