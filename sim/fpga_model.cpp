// The FPGA top at transaction level: the register file of rtl/top/regmap.json (the generated
// sim/register_file.hpp) over the blocks' behaviour, advanced event by event (sim/fpga_model.hpp).
#include "sim/fpga_model.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "refmodel/encoder/encoder_interp.hpp"
#include "refmodel/serial/frame_scan.hpp"
#include "refmodel/top/irq.hpp"
#include "refmodel/top/watchdog.hpp"
#include "sim/register_file.hpp"

namespace nf::sim {

namespace ref = nf::ref;
namespace reg = nf::dsp::hal::reg;
using regfile::bit;
using regfile::field;
using regfile::Id;
using regfile::place;

namespace {

constexpr std::uint64_t kNever = std::numeric_limits<std::uint64_t>::max();
constexpr int kPorts = reg::uart::kCount;
constexpr int kHostPort = static_cast<int>(reg::uart::Port::kHost);
// Each receive port's sys.irq_status field, by uart instance.
namespace irq = reg::sys::irq_status;
constexpr std::array<std::uint16_t, kPorts> kPortIrq{irq::kFog, irq::kIncl,  irq::kCompass,
                                                     irq::kGps, irq::kSpare, irq::kHost};
// The line flags as rx_data.flags holds them: {noise, break, parity error, framing error}.
constexpr std::uint8_t kFramingError = 1u, kParityError = 2u, kLineErrors = 7u;

// Events, in the order they are taken when they fall on the same clock.
enum class Ev : int { kNone = 0, kPwm, kPwmWatchdog, kTrip, kAdc, kFaultTime, kWdog, kTake, kLine, kTx };

// Receiver and transmitter rate: the 16x oversampling tick is f_clk * inc / 2^24.
double clocks_per_bit(std::uint32_t inc) { return 16.0 * 16777216.0 / static_cast<double>(inc); }

struct LineByte {
  std::uint8_t data;
  std::uint8_t flags;     // as rx_data.flags
  std::uint64_t ready;    // readable from this clock (the middle of the stop bit)
  std::uint32_t time_us;  // start-bit time
};

struct Burst {
  std::vector<LineByte> bytes;
  std::size_t next = 0;
};

struct RxByte {
  std::uint8_t data, flags;
  bool gap;
  std::uint32_t time_us;
};

struct ScanByte {  // ref::serial::scan_frames' input, with its time
  std::uint8_t data;
  bool err, gap;
  std::uint32_t time_us;
};

struct FrameWord {
  std::uint16_t word;  // frame_data's data, first and last fields
  std::uint32_t time_us;
};

struct Port {
  // line
  std::deque<Burst> line;
  std::uint64_t line_free = 0;  // host port: the end of what is queued
  // byte mode
  std::deque<RxByte> rx;
  bool overrun = false, gap_next = false;
  std::uint16_t overrun_count = 0;
  std::uint32_t byte_time = 0;
  // frame mode
  std::vector<ScanByte> scan;
  std::deque<FrameWord> frames;
  std::size_t frames_waiting = 0;  // frames whose first word is still in `frames` (their times)
  std::uint32_t frame_time = 0;
  bool frame_overflow = false;
  std::uint16_t frame_drop_count = 0;
  std::uint32_t cnt_good = 0, cnt_checksum = 0, cnt_skipped = 0, cnt_overrun = 0, cnt_line_err = 0;
};

struct Tx {
  std::deque<std::uint8_t> fifo;
  bool busy = false, dropped = false;
  std::uint8_t current = 0;
  std::uint64_t end = kNever;
};

struct Enc {
  ref::encoder::Config cfg{};
  ref::encoder::Tracker tracker;
  ref::encoder::StatsTracker stats;
  std::uint32_t sample_count = 0;
  std::uint64_t next = kNever;  // next conversion start
  std::uint16_t cap_phase = 0, cap_magnitude = 0;
  bool amplitude_now = false;
};

struct Pwm {
  bool fault_latched = false, wd_tripped = false;
  int wd_count = 0;
  std::uint16_t period_count = 0;
  ref::pwm::PwmPeriod gen;
  std::uint64_t next = 0;  // next period start on the grid
  // The period being run, to integrate it again with a turn-off inside it.
  bool have_period = false;
  std::uint64_t start = 0, end = 0;
  std::uint32_t off_from = 0;
  std::int16_t run_duty = 0;
  std::uint16_t run_top = 0;
  std::uint8_t run_dead = 0;
  bool latched_at_start = false;
  ref::pwm::PwmPeriod gen_at_start;
  std::shared_ptr<const Plant::MotorSnapshot> snap;
  std::uint64_t trip = kNever;  // the over-current comparator falls here (raises the fault)
};

}  // namespace

struct FpgaModel::Impl final : regfile::Hardware {
  Impl(Plant& p, const FpgaModelConfig& c) : plant(p), cfg(c), regs(*this) { fault_times = plant.fault_times(); }

  Plant& plant;
  FpgaModelConfig cfg;
  FpgaModelStats stats;
  regfile::RegisterFile regs;
  std::uint64_t now = 0;
  // The watchdog's expired level (until a valid kick; wdog_status.expired is set while it is, and
  // the gates are off while that bit is set), as rtl/top's nf_watchdog and nf_top.
  bool wdog_level = false;
  std::uint64_t wdog_restart = 0;
  ref::top::Irq irq;  // its edge detector: the fault bit's event is the rising edge of any fault
  std::array<Port, kPorts> ports;
  Tx tx;
  Enc enc;
  Pwm pwm;
  std::string host_rx;
  std::vector<double> fault_times;
  std::size_t next_fault = 0;

  double seconds(std::uint64_t clk) const { return static_cast<double>(clk) / cfg.clock_hz; }
  // Times are >= 0: rounding half up without the libm call (llround showed in the profile).
  std::uint64_t clocks(double s) const { return static_cast<std::uint64_t>(s * cfg.clock_hz + 0.5); }
  std::uint32_t us(std::uint64_t clk) const {
    return static_cast<std::uint32_t>(static_cast<std::uint64_t>(static_cast<double>(clk) * 1e6 / cfg.clock_hz));
  }

  // ---- the registers' values
  std::uint32_t get(Id id, int inst = 0) const { return regs.get(id, inst); }
  void raise(std::uint16_t bits) { regs.raise(Id::kSysIrqStatus, bits); }
  bool line() const { return (get(Id::kSysIrqStatus) & get(Id::kSysIrqEnable)) != 0; }
  bool wdog_expired() const { return (get(Id::kSysWdogStatus) & reg::sys::wdog_status::kExpired) != 0; }
  bool frame_en(int p) const { return (get(Id::kUartCtrl, p) & reg::uart::ctrl::kFrameEn) != 0; }
  bool readable(int p) const {
    const Port& pt = ports[static_cast<std::size_t>(p)];
    return frame_en(p) ? !pt.frames.empty() : !pt.rx.empty();
  }
  std::size_t frame_len(int p) const {
    namespace f = reg::uart::frame_cfg;
    return field(get(Id::kUartFrameCfg, p), f::kFrameLenMask, f::kFrameLenShift);
  }
  bool adc_en() const { return (get(Id::kEncCtrl) & reg::enc::ctrl::kAdcEn) != 0; }
  std::uint64_t enc_period() const {
    return std::max<std::uint64_t>(get(Id::kEncAdcPeriod), ref::top::Consts::kAdcMinPeriod);
  }  // a conversion's length
  bool pwm_enable() const { return (get(Id::kPwmCtrl) & reg::pwm::ctrl::kEnable) != 0; }
  std::uint16_t pwm_top() const { return static_cast<std::uint16_t>(get(Id::kPwmTop)); }
  std::uint8_t pwm_dead() const { return static_cast<std::uint8_t>(get(Id::kPwmDeadtime)); }
  int pwm_watchdog() const { return static_cast<int>(get(Id::kPwmWatchdog)); }
  std::uint64_t pwm_len() const { return 2u * std::max<std::uint64_t>(pwm_top(), ref::pwm::Traits::kMinTop); }

  // ---- PWM stepping and the plant's clock
  bool stepping_with(std::uint32_t irq_enable) const {
    return pwm_enable() || (irq_enable & reg::sys::irq_status::kPwmPeriod) != 0 || !plant.motor_at_rest();
  }
  bool stepping() const { return stepping_with(get(Id::kSysIrqEnable)); }
  // The motor at rest until `clk` (when not stepped, the plant lags behind).
  void sync_plant(std::uint64_t clk) {
    if (plant.motor_time_s() < seconds(clk)) plant.rest_until(seconds(clk));
  }
  // Idle periods on the grid up to now: counted, the watchdog counting, the legs off.
  void pwm_idle_catch_up() {
    if (now < pwm.next) return;
    const std::uint64_t k = (now - pwm.next) / pwm_len() + 1;
    pwm.period_count = static_cast<std::uint16_t>(pwm.period_count + k);
    pwm.wd_count = static_cast<int>(std::min<std::uint64_t>(static_cast<std::uint64_t>(pwm.wd_count) + k, 255));
    pwm.gen.run(0, pwm_top(), pwm_dead(), 0);
    pwm.next += k * pwm_len();
    pwm.have_period = false;
  }
  // The idle PWM watchdog's trip: the period start at which the count reaches cfg_watchdog.
  std::uint64_t pwm_idle_watchdog_clock() const {
    if (pwm_watchdog() == 0 || pwm.wd_tripped) return kNever;
    const int j = std::max(0, pwm_watchdog() - pwm.wd_count);
    return pwm.next + static_cast<std::uint64_t>(j) * pwm_len();
  }
  // Any fault source (rtl/top: fault_any, the fault bit's level).
  bool fault_any() const {
    const ref::encoder::Output& o = enc.tracker.output();
    return pwm.fault_latched || pwm.wd_tripped || o.fault_amplitude || o.fault_overspeed || wdog_level;
  }
  void fault_edge() {
    ref::top::IrqInput in;
    in.edge = bit(fault_any(), reg::sys::irq_status::kFault);
    raise(irq.outputs(in).status_set);
    irq.tick(in);
  }

  BridgeTiming timing() const { return BridgeTiming{cfg.clock_hz, cfg.bridge_substeps}; }

  void pwm_period_start() {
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
    pwm.run_duty = static_cast<std::int16_t>(get(Id::kPwmDuty));  // the duty written last: taken now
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
  void run_current_period() {
    const BridgePeriod b = plant.pwm_period(pwm.gen, pwm.run_duty, pwm.run_top, pwm.run_dead, pwm.off_from,
                                            pwm.latched_at_start, timing());
    pwm.trip = b.latched ? pwm.start + static_cast<std::uint64_t>(std::ceil(b.trip_offset_s * cfg.clock_hz)) : kNever;
  }
  // The gates forced off from `clk` inside the period being run: integrate it again.
  void pwm_turn_off_at(std::uint64_t clk) {
    if (!pwm.have_period || pwm.off_from != ref::pwm::PwmPeriod::kNoTurnOff || !pwm.snap || clk >= pwm.end) return;
    plant.restore(*pwm.snap);
    pwm.gen = pwm.gen_at_start;
    pwm.off_from = static_cast<std::uint32_t>(clk - pwm.start);
    run_current_period();
  }

  // ---- encoder
  void enc_sample_at(std::uint64_t clk) {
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
  void enc_catch_up() {
    if (!adc_en() || now < enc.next) return;
    const std::uint64_t n = (now - enc.next) / enc_period() + 1;
    enc.sample_count += static_cast<std::uint32_t>(n - 1);
    enc_sample_at(enc.next + (n - 1) * enc_period());
    enc.next += n * enc_period();
  }

  // ---- serial receive
  void take_transmission(int port) {
    const SensorPort sp = static_cast<SensorPort>(port);
    sync_plant(now);
    Transmission t = plant.take(sp);
    if (!t.sent || get(Id::kUartBaud, port) == 0) return;
    queue_bytes(port, t.bytes.data(), t.bytes.size(), clocks(t.start_s), cfg.clock_hz / t.baud);
  }
  void queue_bytes(int port, const std::uint8_t* data, std::size_t n, std::uint64_t start, double bit_clocks) {
    std::uint8_t flags = 0;
    const double rx_bit = clocks_per_bit(get(Id::kUartBaud, port));
    if (std::abs(bit_clocks / rx_bit - 1.0) > 0.03) flags |= kFramingError;
    if ((get(Id::kUartCtrl, port) & reg::uart::ctrl::kParityMask) != 0) flags |= kParityError;  // the sender has none
    Burst b;
    b.bytes.reserve(n);
    for (std::size_t i = 0; i < n; ++i) {
      const double s = static_cast<double>(start) + static_cast<double>(i) * 10.0 * bit_clocks;
      b.bytes.push_back({data[i], flags, static_cast<std::uint64_t>(s + 9.5 * bit_clocks + 0.5),
                         us(static_cast<std::uint64_t>(s + 0.5))});
    }
    ports[static_cast<std::size_t>(port)].line.push_back(std::move(b));
  }
  // The clock of the port's next line event: its next byte (byte mode) or its burst's last byte and
  // the assembler's latency (frame mode).
  std::uint64_t line_event(int port) const {
    const Port& pt = ports[static_cast<std::size_t>(port)];
    if (pt.line.empty()) return kNever;
    const Burst& b = pt.line.front();
    if (!frame_en(port)) return b.bytes[b.next].ready;
    return b.bytes.back().ready + frame_len(port) + 3;
  }
  void line_deliver(int port) {
    Port& pt = ports[static_cast<std::size_t>(port)];
    Burst& b = pt.line.front();
    if (!frame_en(port)) {
      receive_byte(port, b.bytes[b.next]);
      ++b.next;
    } else {
      for (; b.next < b.bytes.size(); ++b.next) {
        const LineByte& lb = b.bytes[b.next];
        const bool err = (lb.flags & kLineErrors) != 0;
        if (err) ++pt.cnt_line_err;
        pt.scan.push_back({lb.data, err, false, lb.time_us});
      }
      scan(port);
    }
    if (b.next >= b.bytes.size()) pt.line.pop_front();
  }
  void receive_byte(int port, const LineByte& lb) {
    Port& pt = ports[static_cast<std::size_t>(port)];
    if (pt.rx.size() >= cfg.rx_fifo_bytes) {
      pt.overrun = true;
      pt.gap_next = true;
      ++pt.overrun_count;
      return;
    }
    // rx_data's valid rising is the event (rtl/top/nf_rx_port): a byte into an empty FIFO.
    if (pt.rx.empty()) raise(kPortIrq[static_cast<std::size_t>(port)]);
    pt.rx.push_back({lb.data, lb.flags, pt.gap_next, lb.time_us});
    pt.gap_next = false;
  }
  // The frame assembler on whole bytes: ref::serial::scan_frames (nf_frame_asm's rules), the good
  // frames into the frame FIFO whole or dropped whole.
  void scan(int port) {
    Port& pt = ports[static_cast<std::size_t>(port)];
    namespace f = reg::uart::frame_cfg;
    const std::uint32_t fc = get(Id::kUartFrameCfg, port), sync = get(Id::kUartSync, port);
    const unsigned kind = field(fc, f::kChecksumMask, f::kChecksumShift);
    const ref::FrameProfile p{"",
                              {static_cast<std::uint8_t>(sync), static_cast<std::uint8_t>(sync >> 8),
                               static_cast<std::uint8_t>(sync >> 16), static_cast<std::uint8_t>(sync >> 24)},
                              static_cast<std::uint8_t>(field(fc, f::kSyncLenMask, f::kSyncLenShift)),
                              static_cast<std::uint8_t>(frame_len(port)),
                              static_cast<ref::ChecksumKind>(std::min(kind, 4u)),
                              static_cast<std::uint8_t>(get(Id::kUartChecksumFrom, port)),
                              0};
    if (kind > 4 || !ref::profile_is_valid(p)) {
      pt.cnt_skipped += static_cast<std::uint32_t>(pt.scan.size());
      pt.scan.clear();
      return;
    }
    const ref::serial::ScanResult r = ref::serial::scan_frames(pt.scan, p);
    const std::size_t len = p.frame_len;
    for (const std::size_t i : r.frames) {
      ++pt.cnt_good;
      ++stats.frames;
      if (pt.frames.size() + len > cfg.frame_fifo_words || pt.frames_waiting >= cfg.frame_fifo_frames) {
        pt.frame_overflow = true;
        ++pt.frame_drop_count;
        continue;
      }
      namespace d = reg::uart::frame_data;
      for (std::size_t k = 0; k < len; ++k)
        pt.frames.push_back({static_cast<std::uint16_t>(place(pt.scan[i + k].data, d::kDataMask, d::kDataShift) |
                                                        bit(k == 0, d::kFirst) | bit(k + 1 == len, d::kLast)),
                             pt.scan[i].time_us});
      ++pt.frames_waiting;
      raise(kPortIrq[static_cast<std::size_t>(port)]);
    }
    pt.cnt_checksum += r.checksum_errors;
    pt.cnt_skipped += r.skipped;
    pt.scan.erase(pt.scan.begin(), pt.scan.end() - static_cast<std::ptrdiff_t>(r.held));
  }

  // ---- output UART
  void tx_start_next() {
    const std::uint32_t baud = get(Id::kTxBaud);
    if (tx.busy || tx.fifo.empty() || baud == 0) return;
    tx.current = tx.fifo.front();
    tx.fifo.pop_front();
    tx.busy = true;
    const std::uint32_t ctrl = get(Id::kTxCtrl);
    const int bits =
        1 + 8 + ((ctrl & reg::tx::ctrl::kParityMask) != 0 ? 1 : 0) + ((ctrl & reg::tx::ctrl::kStop2) != 0 ? 2 : 1);
    tx.end = now + static_cast<std::uint64_t>(std::llround(bits * clocks_per_bit(baud)));
    if (tx.fifo.empty()) raise(reg::sys::irq_status::kTxEmpty);
  }
  void tx_done() {
    host_rx.push_back(static_cast<char>(tx.current));
    tx.busy = false;
    tx.end = kNever;
    tx_start_next();
  }

  // ---- watchdog (ref::top::Watchdog's contract, event by event)
  std::uint64_t wdog_clock() const {
    const std::uint32_t timeout = get(Id::kSysWdogTimeout);
    if (timeout == 0 || wdog_level) return kNever;
    return wdog_restart + static_cast<std::uint64_t>(timeout) * clocks(1e-3);
  }
  void wdog_expire() {
    wdog_level = true;
    regs.raise(Id::kSysWdogStatus, reg::sys::wdog_status::kExpired);
    pwm_turn_off_at(now);
  }

  // ---- events
  std::uint64_t next_event(Ev& ev, int& which) {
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
    for (int p = 0; p < kSensorPorts; ++p)
      consider(clocks(plant.next_start_s(static_cast<SensorPort>(p))), Ev::kTake, p);
    for (int p = 0; p < kPorts; ++p) consider(line_event(p), Ev::kLine, p);
    consider(tx.end, Ev::kTx, 0);
    return best;
  }
  void process(Ev ev, int which) {
    process_event(ev, which);
    fault_edge();
  }
  void process_event(Ev ev, int which) {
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
  bool wait(std::uint64_t deadline) {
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

  // ---- the blocks behind the register file (regfile::Hardware)
  void before(regfile::Block b) override {
    if (b == regfile::Block::kEnc) enc_catch_up();
    if (b == regfile::Block::kPwm && !stepping()) pwm_idle_catch_up();
  }
  std::uint32_t value(Id id, int p) override;
  std::uint16_t pop(Id id, int p) override;
  void push(Id id, int p, std::uint16_t v) override;
  void pulse(Id id, int p, std::uint16_t bits) override;
  void written(Id id, int p, std::uint32_t old) override;
};

std::uint32_t FpgaModel::Impl::value(Id id, int p) {
  const Port& pt = ports[static_cast<std::size_t>(p)];
  const ref::encoder::Output& o = enc.tracker.output();
  const ref::encoder::Stats& s = enc.stats.stats();
  auto bits = [](std::int32_t v, int shift) { return static_cast<std::uint32_t>(v >> shift) & 0xFFFFu; };
  switch (id) {
    case Id::kSysTime: return us(now);
    case Id::kSysIrqRaw: {
      std::uint16_t v = static_cast<std::uint16_t>(bit(fault_any(), irq::kFault) | bit(tx.fifo.empty(), irq::kTxEmpty));
      for (int k = 0; k < kPorts; ++k)
        v = static_cast<std::uint16_t>(v | bit(readable(k), kPortIrq[static_cast<std::size_t>(k)]));
      return v;
    }
    case Id::kUartStatus: {
      namespace f = reg::uart::status;
      return place(static_cast<unsigned>(std::min<std::size_t>(pt.rx.size(), 63)), f::kFifoCountMask,
                   f::kFifoCountShift) |
             bit(pt.overrun, f::kOverrun) | bit(!pt.rx.empty(), f::kByteValid) |
             bit(!pt.frames.empty(), f::kFrameValid) | bit(pt.frame_overflow, f::kFrameOverflow);
    }
    case Id::kUartByteTime: return pt.byte_time;
    case Id::kUartFrameTime: return pt.frame_time;
    case Id::kUartOverrunCount: return pt.overrun_count;
    case Id::kUartCntGood: return pt.cnt_good;
    case Id::kUartCntChecksum: return pt.cnt_checksum;
    case Id::kUartCntSkipped: return pt.cnt_skipped;
    case Id::kUartCntOverrun: return pt.cnt_overrun;
    case Id::kUartCntLineErr: return pt.cnt_line_err;
    case Id::kUartFrameFifoCount: return static_cast<std::uint32_t>(pt.frames.size());
    case Id::kUartFrameDropCount: return pt.frame_drop_count;
    case Id::kTxStatus: {
      namespace f = reg::tx::status;
      return place(static_cast<unsigned>(std::min<std::size_t>(cfg.tx_fifo_bytes - tx.fifo.size(), 255)), f::kFreeMask,
                   f::kFreeShift) |
             bit(tx.busy, f::kBusy) | bit(tx.fifo.empty(), f::kEmpty) | bit(tx.dropped, f::kDropped);
    }
    case Id::kEncPosition:  // its read_strobe: phase and magnitude captured with it
      enc.cap_phase = o.phase;
      enc.cap_magnitude = o.magnitude;
      return static_cast<std::uint32_t>(o.position);
    case Id::kEncPhase: return enc.cap_phase;
    case Id::kEncMagnitude: return enc.cap_magnitude;
    case Id::kEncIndexPosition: return static_cast<std::uint32_t>(o.index_position);
    case Id::kEncStatus: {
      namespace f = reg::enc::status;
      return bit(o.index_seen, f::kIndexSeen) | bit(o.fault_amplitude, f::kFaultAmplitude) |
             bit(o.fault_overspeed, f::kFaultOverspeed) | bit(enc.amplitude_now, f::kAmplitudeNow) |
             place(enc.sample_count, f::kSampleCountMask, f::kSampleCountShift);
    }
    // The calibration extremes: bits 16:1 (sin, cos) and 17:2 (sum, diff) of the registers.
    case Id::kEncStatSinMin: return bits(s.sin.min, 1);
    case Id::kEncStatSinMax: return bits(s.sin.max, 1);
    case Id::kEncStatCosMin: return bits(s.cos.min, 1);
    case Id::kEncStatCosMax: return bits(s.cos.max, 1);
    case Id::kEncStatSumMin: return bits(s.sum.min, 2);
    case Id::kEncStatSumMax: return bits(s.sum.max, 2);
    case Id::kEncStatDiffMin: return bits(s.diff.min, 2);
    case Id::kEncStatDiffMax: return bits(s.diff.max, 2);
    case Id::kPwmStatus:
      return bit(pwm.fault_latched, reg::pwm::status::kFaultLatched) | bit(pwm.wd_tripped, reg::pwm::status::kWatchdog);
    case Id::kPwmPeriodCount: return pwm.period_count;
    default: return 0;
  }
}

std::uint16_t FpgaModel::Impl::pop(Id id, int p) {
  Port& pt = ports[static_cast<std::size_t>(p)];
  if (id == Id::kUartRxData) {
    namespace f = reg::uart::rx_data;
    if (pt.rx.empty()) return 0;
    const RxByte b = pt.rx.front();
    pt.rx.pop_front();
    pt.byte_time = b.time_us;
    return static_cast<std::uint16_t>(f::kValid | place(b.data, f::kDataMask, f::kDataShift) |
                                      place(b.flags, f::kFlagsMask, f::kFlagsShift) | bit(b.gap, f::kGap));
  }
  if (id == Id::kUartFrameData) {
    if (pt.frames.empty()) return 0;
    const FrameWord w = pt.frames.front();
    pt.frames.pop_front();
    if (w.word & reg::uart::frame_data::kFirst) {
      pt.frame_time = w.time_us;
      --pt.frames_waiting;
    }
    return static_cast<std::uint16_t>(reg::uart::frame_data::kValid | w.word);
  }
  return 0;
}

void FpgaModel::Impl::push(Id id, int, std::uint16_t v) {
  if (id == Id::kSysWdogKick && v == ref::top::Watchdog::kKickValue) {
    wdog_restart = now;
    wdog_level = false;
  }
  if (id == Id::kTxData) {
    if (tx.fifo.size() >= cfg.tx_fifo_bytes) {
      tx.dropped = true;
    } else {
      tx.fifo.push_back(static_cast<std::uint8_t>(v));
      tx_start_next();
    }
  }
}

void FpgaModel::Impl::pulse(Id id, int p, std::uint16_t v) {
  Port& pt = ports[static_cast<std::size_t>(p)];
  switch (id) {
    case Id::kUartCmd:
      if (v & reg::uart::cmd::kClearOverrun) pt.overrun = false;
      if (v & reg::uart::cmd::kClearFrameOverflow) pt.frame_overflow = false;
      break;
    case Id::kTxCmd:
      if (v & reg::tx::cmd::kClearDropped) tx.dropped = false;
      break;
    case Id::kEncCmd: {
      // clear and fault_clear both drive nf_encoder_interp's clear_i (the sticky faults and
      // index_seen; the position keeps counting), as rtl/top wires them; stat_clear the extremes.
      namespace f = reg::enc::cmd;
      if (v & f::kStatClear) enc.stats.update(false, 0, 0, true);
      if (v & (f::kClear | f::kFaultClear))
        enc.tracker.update(false, 0, 0, false, enc.cfg.amp_min, enc.cfg.amp_max, true);
      break;
    }
    case Id::kPwmCmd:
      if (v & reg::pwm::cmd::kFaultClear) {
        if (!plant.over_current()) pwm.fault_latched = false;
        pwm.wd_tripped = false;
        pwm.wd_count = 0;
      }
      break;
    default: break;
  }
}

void FpgaModel::Impl::written(Id id, int, std::uint32_t old) {
  const std::uint32_t v = get(id);
  switch (id) {
    case Id::kSysIrqEnable:
      if ((v & reg::sys::irq_status::kPwmPeriod) && !stepping_with(old)) pwm_idle_catch_up();
      break;
    case Id::kSysWdogTimeout:
      if (old == 0) wdog_restart = now;  // the count was held at zero
      break;
    case Id::kSysWdogStatus:
      if (wdog_level) regs.raise(Id::kSysWdogStatus, reg::sys::wdog_status::kExpired);  // set again at once
      break;
    case Id::kTxBaud: tx_start_next(); break;
    case Id::kEncCtrl:
      if ((v & reg::enc::ctrl::kAdcEn) && !(old & reg::enc::ctrl::kAdcEn)) enc.next = now + enc_period();
      if (!(v & reg::enc::ctrl::kAdcEn)) enc.next = kNever;
      break;
    case Id::kEncAdcPeriod:
      if (adc_en()) enc.next = now + enc_period();
      break;
    case Id::kEncSinOffset: enc.cfg.sin_offset = static_cast<std::int16_t>(v); break;
    case Id::kEncCosOffset: enc.cfg.cos_offset = static_cast<std::int16_t>(v); break;
    case Id::kEncSinGain: enc.cfg.sin_gain = static_cast<std::uint16_t>(v); break;
    case Id::kEncCosGain: enc.cfg.cos_gain = static_cast<std::uint16_t>(v); break;
    case Id::kEncQuad: enc.cfg.quad = static_cast<std::int16_t>(v); break;
    case Id::kEncAmpMin: enc.cfg.amp_min = static_cast<std::uint16_t>(v); break;
    case Id::kEncAmpMax: enc.cfg.amp_max = static_cast<std::uint16_t>(v); break;
    case Id::kPwmCtrl:
      if ((old & reg::pwm::ctrl::kEnable) && !pwm_enable()) pwm_turn_off_at(now);
      break;
    case Id::kPwmDuty: pwm.wd_count = 0; break;
    default: break;
  }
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
