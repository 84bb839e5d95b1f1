// The FPGA top at transaction level: the register file of rtl/top/regmap.json over the blocks'
// behaviour, advanced event by event (sim/fpga_model.hpp).
#include "sim/fpga_model.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>
#include <vector>

#include "refmodel/encoder/encoder_interp.hpp"
#include "refmodel/serial/checksum.hpp"
#include "refmodel/serial/frame_profile.hpp"
#include "sim/fpga_regs.hpp"

namespace nf::sim {

namespace ref = nf::ref;
namespace r = fpga_regs;

namespace {

constexpr std::uint64_t kNever = std::numeric_limits<std::uint64_t>::max();
constexpr int kPorts = 6;
constexpr int kHostPort = 5;

// Events, in the order they are taken when they fall on the same clock.
enum class Ev : int { kNone = 0, kPwm, kPwmWatchdog, kTrip, kAdc, kFaultTime, kWdog, kTake, kLine, kTx };

// Receiver and transmitter rate: the 16x oversampling tick is f_clk * inc / 2^24.
double clocks_per_bit(std::uint32_t inc) { return 16.0 * 16777216.0 / static_cast<double>(inc & 0xFFFFFFu); }

struct LineByte {
  std::uint8_t data;
  std::uint8_t flags;     // {noise, break, parity error, framing error}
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

struct ScanByte {
  std::uint8_t data;
  std::uint32_t time_us;
  bool err, gap;
};

struct FrameWord {
  std::uint16_t word;  // data | first << 8 | last << 9
  std::uint32_t time_us;
};

struct Port {
  // registers
  std::uint16_t ctrl = 0, frame_cfg = 0, checksum_from = 0;
  std::uint32_t baud = 0, sync = 0;
  // line
  std::deque<Burst> line;
  std::uint64_t line_free = 0;  // host port: the end of what is queued
  // byte mode
  std::deque<RxByte> rx;
  bool overrun = false, gap_next = false;
  std::uint16_t overrun_count = 0;
  std::uint32_t byte_time = 0;
  // frame mode
  std::deque<ScanByte> scan;
  std::deque<FrameWord> frames;
  std::size_t frames_waiting = 0;  // frames whose first word is still in `frames` (their times)
  std::uint32_t frame_time = 0;
  bool frame_overflow = false;
  std::uint16_t frame_drop_count = 0;
  std::uint32_t cnt_good = 0, cnt_checksum = 0, cnt_skipped = 0, cnt_overrun = 0, cnt_line_err = 0;

  bool frame_en() const { return (ctrl & r::uart::kCtrlFrameEn) != 0; }
  bool readable() const { return frame_en() ? !frames.empty() : !rx.empty(); }
};

struct Tx {
  std::uint16_t ctrl = 0;
  std::uint32_t baud = 0;
  std::deque<std::uint8_t> fifo;
  bool busy = false, dropped = false;
  std::uint8_t current = 0;
  std::uint64_t end = kNever;
};

struct Enc {
  std::uint16_t ctrl = 0, adc_period = 0x1388;
  ref::encoder::Config cfg{};
  ref::encoder::Tracker tracker;
  ref::encoder::StatsTracker stats;
  std::uint32_t sample_count = 0;
  std::uint64_t next = kNever;  // next conversion start
  std::uint16_t cap_phase = 0, cap_magnitude = 0;
  bool amplitude_now = false;
  bool adc_en() const { return (ctrl & 1u) != 0; }
  std::uint64_t period() const { return std::max<std::uint64_t>(adc_period, 68); }  // a conversion's length
};

struct Pwm {
  std::uint16_t ctrl = 0, top = 0x09C4, deadtime = 0x32, watchdog = 0;
  std::int16_t duty = 0;  // the shadow register: taken at the next period start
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
  bool enable() const { return (ctrl & 1u) != 0; }
  std::uint64_t len() const { return 2u * std::max<std::uint64_t>(top, ref::pwm::Traits::kMinTop); }
};

}  // namespace

struct FpgaModel::Impl {
  Impl(Plant& p, const FpgaModelConfig& c) : plant(p), cfg(c) {
    fault_times = plant.fault_times();
  }

  Plant& plant;
  FpgaModelConfig cfg;
  FpgaModelStats stats;
  std::uint64_t now = 0;
  std::array<std::uint16_t, 4096> shadow{};
  // sys
  std::uint16_t scratch = 0, irq_status = 0, irq_enable = 0, wdog_timeout = 0;
  // The watchdog's expired level (until a valid kick) and the w1c bit it sets (the gates are off
  // while the bit is set), as rtl/top's nf_watchdog and nf_top.
  bool wdog_level = false, wdog_expired = false;
  std::uint64_t wdog_restart = 0;
  bool fault_was = false;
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
  void raise(std::uint16_t bits) { irq_status = static_cast<std::uint16_t>(irq_status | bits); }
  bool line() const { return (irq_status & irq_enable) != 0; }

  // ---- PWM stepping and the plant's clock
  bool stepping() const {
    return pwm.enable() || (irq_enable & r::sys::kIrqPwmPeriod) != 0 || !plant.motor_at_rest();
  }
  // The motor at rest until `clk` (when not stepped, the plant lags behind).
  void sync_plant(std::uint64_t clk) {
    if (plant.motor_time_s() < seconds(clk)) plant.rest_until(seconds(clk));
  }
  // Idle periods on the grid up to now: counted, the watchdog counting, the legs off.
  void pwm_idle_catch_up() {
    if (now < pwm.next) return;
    const std::uint64_t k = (now - pwm.next) / pwm.len() + 1;
    pwm.period_count = static_cast<std::uint16_t>(pwm.period_count + k);
    pwm.wd_count = static_cast<int>(std::min<std::uint64_t>(static_cast<std::uint64_t>(pwm.wd_count) + k, 255));
    pwm.gen.run(0, pwm.top, static_cast<std::uint8_t>(pwm.deadtime), 0);
    pwm.next += k * pwm.len();
    pwm.have_period = false;
  }
  // The idle PWM watchdog's trip: the period start at which the count reaches cfg_watchdog.
  std::uint64_t pwm_idle_watchdog_clock() const {
    if (pwm.watchdog == 0 || pwm.wd_tripped) return kNever;
    const int j = std::max(0, static_cast<int>(pwm.watchdog & 0xFF) - pwm.wd_count);
    return pwm.next + static_cast<std::uint64_t>(j) * pwm.len();
  }
  void pwm_watchdog_trip() { pwm.wd_tripped = true; }
  // The fault interrupt is the rising edge of any fault source (rtl/top nf_irq: fault_any).
  bool fault_any() const {
    const ref::encoder::Output& o = enc.tracker.output();
    return pwm.fault_latched || pwm.wd_tripped || o.fault_amplitude || o.fault_overspeed || wdog_level;
  }
  void fault_edge() {
    const bool f = fault_any();
    if (f && !fault_was) raise(r::sys::kIrqFault);
    fault_was = f;
  }

  BridgeTiming timing() const { return BridgeTiming{cfg.clock_hz, cfg.bridge_substeps}; }

  void pwm_period_start() {
    const std::uint64_t p = pwm.next;
    sync_plant(p);
    ++stats.pwm_periods;
    const std::uint8_t wd = static_cast<std::uint8_t>(pwm.watchdog & 0xFF);
    if (wd != 0 && pwm.wd_count >= wd && !pwm.wd_tripped) pwm_watchdog_trip();
    pwm.wd_count = std::min(pwm.wd_count + 1, 255);
    const bool off = !pwm.enable() || pwm.fault_latched || pwm.wd_tripped || wdog_expired;
    pwm.have_period = true;
    pwm.start = p;
    pwm.end = p + pwm.len();
    pwm.off_from = off ? 0 : ref::pwm::PwmPeriod::kNoTurnOff;
    pwm.run_duty = pwm.duty;
    pwm.run_top = pwm.top;
    pwm.run_dead = static_cast<std::uint8_t>(pwm.deadtime);
    pwm.latched_at_start = pwm.fault_latched;
    pwm.gen_at_start = pwm.gen;
    pwm.snap = off ? nullptr : plant.snapshot();
    run_current_period();
    pwm.period_count = static_cast<std::uint16_t>(pwm.period_count + 1);
    pwm.next = pwm.end;
    raise(r::sys::kIrqPwmPeriod);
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
    if (!enc.adc_en() || now < enc.next) return;
    const std::uint64_t n = (now - enc.next) / enc.period() + 1;
    enc.sample_count += static_cast<std::uint32_t>(n - 1);
    enc_sample_at(enc.next + (n - 1) * enc.period());
    enc.next += n * enc.period();
  }

  // ---- serial receive
  void take_transmission(int port) {
    const SensorPort sp = static_cast<SensorPort>(port);
    sync_plant(now);
    Transmission t = plant.take(sp);
    Port& pt = ports[static_cast<std::size_t>(port)];
    if (!t.sent || (pt.baud & 0xFFFFFFu) == 0) return;
    queue_bytes(pt, t.bytes.data(), t.bytes.size(), clocks(t.start_s), cfg.clock_hz / t.baud);
  }
  void queue_bytes(Port& pt, const std::uint8_t* data, std::size_t n, std::uint64_t start, double bit_clocks) {
    std::uint8_t flags = 0;
    const double rx_bit = clocks_per_bit(pt.baud);
    if (std::abs(bit_clocks / rx_bit - 1.0) > 0.03) flags |= 1u;         // framing error
    if ((pt.ctrl & r::uart::kCtrlParityMask) != 0) flags |= 2u;          // the sender has no parity bit
    Burst b;
    b.bytes.reserve(n);
    for (std::size_t i = 0; i < n; ++i) {
      const double s = static_cast<double>(start) + static_cast<double>(i) * 10.0 * bit_clocks;
      b.bytes.push_back({data[i], flags, static_cast<std::uint64_t>(s + 9.5 * bit_clocks + 0.5),
                         us(static_cast<std::uint64_t>(s + 0.5))});
    }
    pt.line.push_back(std::move(b));
  }
  // The clock of the port's next line event: its next byte (byte mode) or its burst's last byte and
  // the assembler's latency (frame mode).
  std::uint64_t line_event(const Port& pt) const {
    if (pt.line.empty()) return kNever;
    const Burst& b = pt.line.front();
    if (!pt.frame_en()) return b.bytes[b.next].ready;
    return b.bytes.back().ready + (pt.frame_cfg >> 3 & 0x7Fu) + 3;
  }
  void line_deliver(int port) {
    Port& pt = ports[static_cast<std::size_t>(port)];
    Burst& b = pt.line.front();
    if (!pt.frame_en()) {
      receive_byte(port, b.bytes[b.next]);
      ++b.next;
    } else {
      for (; b.next < b.bytes.size(); ++b.next) {
        const LineByte& lb = b.bytes[b.next];
        const bool err = (lb.flags & 7u) != 0;
        if (err) ++pt.cnt_line_err;
        pt.scan.push_back({lb.data, lb.time_us, err, false});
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
    if (pt.rx.empty()) raise(static_cast<std::uint16_t>(1u << port));
    pt.rx.push_back({lb.data, lb.flags, pt.gap_next, lb.time_us});
    pt.gap_next = false;
  }
  // nf_frame_asm's rules on whole bytes: header hunt, checksum, re-scan after a failed candidate.
  void scan(int port) {
    Port& pt = ports[static_cast<std::size_t>(port)];
    const std::size_t sync_len = pt.frame_cfg & 7u;
    const std::size_t len = pt.frame_cfg >> 3 & 0x7Fu;
    const unsigned kind_raw = pt.frame_cfg >> 10 & 7u;
    const std::size_t from = pt.checksum_from & 0x3Fu;
    const auto kind = static_cast<ref::ChecksumKind>(std::min(kind_raw, 4u));
    const std::size_t cs = ref::checksum_size(kind);
    const bool valid = kind_raw <= 4 && sync_len >= 1 && sync_len <= 4 && len <= ref::kMaxFrameLen &&
                       len >= sync_len + cs && from < len - cs;
    auto pop = [&](std::size_t k) {
      pt.cnt_skipped += static_cast<std::uint32_t>(k);
      pt.scan.erase(pt.scan.begin(), pt.scan.begin() + static_cast<std::ptrdiff_t>(k));
    };
    if (!valid) {
      pop(pt.scan.size());
      return;
    }
    while (!pt.scan.empty()) {
      const std::size_t avail = std::min(pt.scan.size(), len);
      bool failed = false;
      for (std::size_t k = 0; k < avail && !failed; ++k) {
        const ScanByte& b = pt.scan[k];
        if (b.err) {
          pop(k + 1);
          failed = true;
        } else if (b.gap && k > 0) {
          pop(k);
          pt.scan.front().gap = false;
          failed = true;
        } else if (k < sync_len && b.data != static_cast<std::uint8_t>(pt.sync >> (8 * k))) {
          pop(1);
          failed = true;
        }
      }
      if (failed) continue;
      if (pt.scan.size() < len) break;
      std::array<std::uint8_t, ref::kMaxFrameLen> f{};
      for (std::size_t i = 0; i < len; ++i) f[i] = pt.scan[i].data;
      const std::uint32_t want = ref::checksum_of(kind, f.data() + from, len - cs - from);
      if (ref::read_checksum(kind, f.data() + len - cs) != want) {
        ++pt.cnt_checksum;
        pop(1);
        continue;
      }
      ++pt.cnt_good;
      ++stats.frames;
      const std::uint32_t t = pt.scan.front().time_us;
      if (pt.frames.size() + len > cfg.frame_fifo_words || pt.frames_waiting >= cfg.frame_fifo_frames) {
        pt.frame_overflow = true;
        ++pt.frame_drop_count;
      } else {
        for (std::size_t i = 0; i < len; ++i)
          pt.frames.push_back({static_cast<std::uint16_t>(f[i] | (i == 0 ? 0x100u : 0u) | (i + 1 == len ? 0x200u : 0u)), t});
        ++pt.frames_waiting;
        raise(static_cast<std::uint16_t>(1u << port));
      }
      pt.scan.erase(pt.scan.begin(), pt.scan.begin() + static_cast<std::ptrdiff_t>(len));
    }
  }

  // ---- output UART
  void tx_start_next() {
    if (tx.busy || tx.fifo.empty() || (tx.baud & 0xFFFFFFu) == 0) return;
    tx.current = tx.fifo.front();
    tx.fifo.pop_front();
    tx.busy = true;
    const int bits = 1 + 8 + ((tx.ctrl & 3u) != 0 ? 1 : 0) + ((tx.ctrl & 4u) != 0 ? 2 : 1);
    tx.end = now + static_cast<std::uint64_t>(std::llround(bits * clocks_per_bit(tx.baud)));
    if (tx.fifo.empty()) raise(r::sys::kIrqTxEmpty);
  }
  void tx_done() {
    host_rx.push_back(static_cast<char>(tx.current));
    tx.busy = false;
    tx.end = kNever;
    tx_start_next();
  }

  // ---- watchdog
  std::uint64_t wdog_clock() const {
    if (wdog_timeout == 0 || wdog_level) return kNever;
    return wdog_restart + static_cast<std::uint64_t>(wdog_timeout) * clocks(1e-3);
  }
  void wdog_expire() {
    wdog_level = true;
    wdog_expired = true;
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
    const bool step = stepping();
    if (step) {
      if (pwm.next < now) pwm_idle_catch_up();
      consider(pwm.next, Ev::kPwm, 0);
      if (enc.adc_en()) {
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
    for (int p = 0; p < kPorts; ++p) consider(line_event(ports[static_cast<std::size_t>(p)]), Ev::kLine, p);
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
        pwm_watchdog_trip();
        break;
      case Ev::kTrip:
        pwm.trip = kNever;
        pwm.fault_latched = true;
        break;
      case Ev::kAdc:
        enc_sample_at(enc.next);
        enc.next += enc.period();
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

  // ---- registers
  std::uint16_t lo_latch(std::uint16_t addr, std::uint32_t v) {
    shadow[static_cast<std::size_t>(addr + 1) & 0xFFFu] = static_cast<std::uint16_t>(v >> 16);
    return static_cast<std::uint16_t>(v & 0xFFFFu);
  }
  std::uint16_t hi(std::uint16_t addr) const { return shadow[addr & 0xFFFu]; }

  std::uint16_t irq_raw() const {
    std::uint16_t v = 0;
    for (int p = 0; p < kPorts; ++p)
      if (ports[static_cast<std::size_t>(p)].readable()) v = static_cast<std::uint16_t>(v | (1u << p));
    const ref::encoder::Output& o = enc.tracker.output();
    if (pwm.fault_latched || pwm.wd_tripped || o.fault_amplitude || o.fault_overspeed || wdog_level) v |= r::sys::kIrqFault;
    if (tx.fifo.empty()) v |= r::sys::kIrqTxEmpty;
    return v;
  }

  std::uint16_t read(std::uint16_t addr);
  void write(std::uint16_t addr, std::uint16_t v);
  std::uint16_t read_port(int p, std::uint16_t off, std::uint16_t addr);
  void write_port(int p, std::uint16_t off, std::uint16_t v);
  std::uint16_t read_enc(std::uint16_t off, std::uint16_t addr);
  void write_enc(std::uint16_t off, std::uint16_t v);
  std::uint16_t read_pwm(std::uint16_t off);
  void write_pwm(std::uint16_t off, std::uint16_t v);
};

std::uint16_t FpgaModel::Impl::read(std::uint16_t addr) {
  ++stats.reads;
  addr &= 0xFFFu;
  if (addr >= r::uart::kBase && addr < r::uart::kBase + kPorts * r::uart::kStride) {
    const int p = (addr - r::uart::kBase) / r::uart::kStride;
    return read_port(p, static_cast<std::uint16_t>((addr - r::uart::kBase) % r::uart::kStride), addr);
  }
  if (addr >= r::enc::kBase && addr < r::pwm::kBase) return read_enc(static_cast<std::uint16_t>(addr - r::enc::kBase), addr);
  if (addr >= r::pwm::kBase && addr < r::pwm::kBase + 0x80) return read_pwm(static_cast<std::uint16_t>(addr - r::pwm::kBase));
  switch (addr) {
    case r::sys::kId: return 0x4E53;
    case r::sys::kVersion: return 0x0100;
    case r::sys::kScratch: return scratch;
    case r::sys::kTimeLo: return lo_latch(addr, us(now));
    case r::sys::kTimeHi: return hi(addr);
    case r::sys::kIrqStatus: return irq_status;
    case r::sys::kIrqEnable: return irq_enable;
    case r::sys::kIrqRaw: return irq_raw();
    case r::sys::kWdogTimeout: return wdog_timeout;
    case r::sys::kWdogStatus: return wdog_expired ? 1 : 0;
    case r::tx::kCtrl: return tx.ctrl;
    case r::tx::kBaudLo: return static_cast<std::uint16_t>(tx.baud);
    case r::tx::kBaudHi: return static_cast<std::uint16_t>(tx.baud >> 16);
    case r::tx::kStatus:
      return static_cast<std::uint16_t>((std::min<std::size_t>(cfg.tx_fifo_bytes - tx.fifo.size(), 255)) |
                                        (tx.busy ? 0x100u : 0u) | (tx.fifo.empty() ? 0x200u : 0u) |
                                        (tx.dropped ? 0x400u : 0u));
    default: return 0;
  }
}

void FpgaModel::Impl::write(std::uint16_t addr, std::uint16_t v) {
  ++stats.writes;
  addr &= 0xFFFu;
  if (addr >= r::uart::kBase && addr < r::uart::kBase + kPorts * r::uart::kStride) {
    const int p = (addr - r::uart::kBase) / r::uart::kStride;
    write_port(p, static_cast<std::uint16_t>((addr - r::uart::kBase) % r::uart::kStride), v);
    return;
  }
  if (addr >= r::enc::kBase && addr < r::pwm::kBase) {
    write_enc(static_cast<std::uint16_t>(addr - r::enc::kBase), v);
    return;
  }
  if (addr >= r::pwm::kBase && addr < r::pwm::kBase + 0x80) {
    write_pwm(static_cast<std::uint16_t>(addr - r::pwm::kBase), v);
    return;
  }
  switch (addr) {
    case r::sys::kScratch: scratch = v; break;
    case r::sys::kIrqStatus: irq_status = static_cast<std::uint16_t>(irq_status & ~v); break;
    case r::sys::kIrqEnable:
      if ((v & r::sys::kIrqPwmPeriod) && !stepping()) pwm_idle_catch_up();
      irq_enable = static_cast<std::uint16_t>(v & 0x1FFu);
      break;
    case r::sys::kWdogTimeout:
      if (wdog_timeout == 0) wdog_restart = now;  // the count was held at zero
      wdog_timeout = v;
      break;
    case r::sys::kWdogKick:
      if (v == 0xA5C3) {
        wdog_restart = now;
        wdog_level = false;
      }
      break;
    case r::sys::kWdogStatus:
      if ((v & 1u) && !wdog_level) wdog_expired = false;  // set again at once while expired
      break;
    case r::tx::kCtrl: tx.ctrl = static_cast<std::uint16_t>(v & 7u); break;
    case r::tx::kBaudLo:
      tx.baud = (tx.baud & 0xFFFF0000u) | v;
      tx_start_next();
      break;
    case r::tx::kBaudHi:
      tx.baud = (tx.baud & 0xFFFFu) | (static_cast<std::uint32_t>(v) << 16);
      tx_start_next();
      break;
    case r::tx::kData:
      if (tx.fifo.size() >= cfg.tx_fifo_bytes) {
        tx.dropped = true;
      } else {
        tx.fifo.push_back(static_cast<std::uint8_t>(v));
        tx_start_next();
      }
      break;
    case r::tx::kCmd:
      if (v & 1u) tx.dropped = false;
      break;
    default: break;
  }
}

std::uint16_t FpgaModel::Impl::read_port(int p, std::uint16_t off, std::uint16_t addr) {
  Port& pt = ports[static_cast<std::size_t>(p)];
  namespace u = r::uart;
  switch (off) {
    case u::kCtrl: return pt.ctrl;
    case u::kBaudLo: return static_cast<std::uint16_t>(pt.baud);
    case u::kBaudHi: return static_cast<std::uint16_t>(pt.baud >> 16);
    case u::kSyncLo: return static_cast<std::uint16_t>(pt.sync);
    case u::kSyncHi: return static_cast<std::uint16_t>(pt.sync >> 16);
    case u::kFrameCfg: return pt.frame_cfg;
    case u::kChecksumFrom: return pt.checksum_from;
    case u::kStatus:
      return static_cast<std::uint16_t>((std::min<std::size_t>(pt.rx.size(), 63)) | (pt.overrun ? 0x100u : 0u) |
                                        (!pt.rx.empty() ? 0x200u : 0u) | (!pt.frames.empty() ? 0x400u : 0u) |
                                        (pt.frame_overflow ? 0x800u : 0u));
    case u::kRxData: {
      if (pt.rx.empty()) return 0;
      const RxByte b = pt.rx.front();
      pt.rx.pop_front();
      pt.byte_time = b.time_us;
      return static_cast<std::uint16_t>(0x8000u | b.data | (b.flags & 0xFu) << 8 | (b.gap ? 0x1000u : 0u));
    }
    case u::kByteTimeLo: return lo_latch(addr, pt.byte_time);
    case u::kFrameData: {
      if (pt.frames.empty()) return 0;
      const FrameWord w = pt.frames.front();
      pt.frames.pop_front();
      if (w.word & 0x100u) {
        pt.frame_time = w.time_us;
        --pt.frames_waiting;
      }
      return static_cast<std::uint16_t>(0x8000u | w.word);
    }
    case u::kFrameTimeLo: return lo_latch(addr, pt.frame_time);
    case u::kOverrunCount: return pt.overrun_count;
    case u::kCntGoodLo: return lo_latch(addr, pt.cnt_good);
    case u::kCntChecksumLo: return lo_latch(addr, pt.cnt_checksum);
    case u::kCntSkippedLo: return lo_latch(addr, pt.cnt_skipped);
    case u::kCntOverrunLo: return lo_latch(addr, pt.cnt_overrun);
    case u::kCntLineErrLo: return lo_latch(addr, pt.cnt_line_err);
    case u::kByteTimeLo + 1:
    case u::kFrameTimeLo + 1:
    case u::kCntGoodLo + 1:
    case u::kCntChecksumLo + 1:
    case u::kCntSkippedLo + 1:
    case u::kCntOverrunLo + 1:
    case u::kCntLineErrLo + 1: return hi(addr);
    case u::kFrameFifoCount: return static_cast<std::uint16_t>(pt.frames.size());
    case u::kFrameDropCount: return pt.frame_drop_count;
    default: return 0;
  }
}

void FpgaModel::Impl::write_port(int p, std::uint16_t off, std::uint16_t v) {
  Port& pt = ports[static_cast<std::size_t>(p)];
  namespace u = r::uart;
  switch (off) {
    case u::kCtrl: pt.ctrl = static_cast<std::uint16_t>(v & 0xFu); break;
    case u::kBaudLo: pt.baud = (pt.baud & 0xFFFF0000u) | v; break;
    case u::kBaudHi: pt.baud = (pt.baud & 0xFFFFu) | (static_cast<std::uint32_t>(v) << 16); break;
    case u::kSyncLo: pt.sync = (pt.sync & 0xFFFF0000u) | v; break;
    case u::kSyncHi: pt.sync = (pt.sync & 0xFFFFu) | (static_cast<std::uint32_t>(v) << 16); break;
    case u::kFrameCfg: pt.frame_cfg = static_cast<std::uint16_t>(v & 0x1FFFu); break;
    case u::kChecksumFrom: pt.checksum_from = static_cast<std::uint16_t>(v & 0x3Fu); break;
    case u::kCmd:
      if (v & 1u) pt.overrun = false;
      if (v & 2u) pt.frame_overflow = false;
      break;
    default: break;
  }
}

std::uint16_t FpgaModel::Impl::read_enc(std::uint16_t off, std::uint16_t addr) {
  namespace e = r::enc;
  enc_catch_up();
  const ref::encoder::Output& o = enc.tracker.output();
  const ref::encoder::Stats& s = enc.stats.stats();
  auto bits = [](std::int32_t v, int shift) { return static_cast<std::uint16_t>(static_cast<std::uint32_t>(v >> shift) & 0xFFFFu); };
  switch (off) {
    case e::kCtrl: return enc.ctrl;
    case e::kAdcPeriod: return enc.adc_period;
    case e::kSinOffset: return static_cast<std::uint16_t>(enc.cfg.sin_offset);
    case e::kCosOffset: return static_cast<std::uint16_t>(enc.cfg.cos_offset);
    case e::kSinGain: return enc.cfg.sin_gain;
    case e::kCosGain: return enc.cfg.cos_gain;
    case e::kQuad: return static_cast<std::uint16_t>(enc.cfg.quad);
    case e::kAmpMin: return enc.cfg.amp_min;
    case e::kAmpMax: return enc.cfg.amp_max;
    case e::kPositionLo:
      enc.cap_phase = o.phase;
      enc.cap_magnitude = o.magnitude;
      return lo_latch(addr, static_cast<std::uint32_t>(o.position));
    case e::kPositionLo + 1: return hi(addr);
    case e::kPhase: return enc.cap_phase;
    case e::kMagnitude: return enc.cap_magnitude;
    case e::kIndexPositionLo: return lo_latch(addr, static_cast<std::uint32_t>(o.index_position));
    case e::kIndexPositionLo + 1: return hi(addr);
    case e::kStatus:
      return static_cast<std::uint16_t>((o.index_seen ? 1u : 0u) | (o.fault_amplitude ? 2u : 0u) |
                                        (o.fault_overspeed ? 4u : 0u) | (enc.amplitude_now ? 8u : 0u) |
                                        (enc.sample_count & 0xFFu) << 8);
    case e::kStatSinMin: return bits(s.sin.min, 1);
    case e::kStatSinMax: return bits(s.sin.max, 1);
    case e::kStatCosMin: return bits(s.cos.min, 1);
    case e::kStatCosMax: return bits(s.cos.max, 1);
    case e::kStatSumMin: return bits(s.sum.min, 2);
    case e::kStatSumMax: return bits(s.sum.max, 2);
    case e::kStatDiffMin: return bits(s.diff.min, 2);
    case e::kStatDiffMax: return bits(s.diff.max, 2);
    default: return 0;
  }
}

void FpgaModel::Impl::write_enc(std::uint16_t off, std::uint16_t v) {
  namespace e = r::enc;
  enc_catch_up();
  switch (off) {
    case e::kCtrl:
      if ((v & 1u) && !enc.adc_en()) enc.next = now + enc.period();
      if (!(v & 1u)) enc.next = kNever;
      enc.ctrl = static_cast<std::uint16_t>(v & 1u);
      break;
    case e::kCmd:
      // clear and fault_clear both drive nf_encoder_interp's clear_i (the sticky faults and
      // index_seen; the position keeps counting), as rtl/top wires them; stat_clear the extremes.
      if (v & 2u) enc.stats.update(false, 0, 0, true);
      if (v & 5u) enc.tracker.update(false, 0, 0, false, enc.cfg.amp_min, enc.cfg.amp_max, true);
      break;
    case e::kAdcPeriod:
      enc.adc_period = v;
      if (enc.adc_en()) enc.next = now + enc.period();
      break;
    case e::kSinOffset: enc.cfg.sin_offset = static_cast<std::int16_t>(v); break;
    case e::kCosOffset: enc.cfg.cos_offset = static_cast<std::int16_t>(v); break;
    case e::kSinGain: enc.cfg.sin_gain = v; break;
    case e::kCosGain: enc.cfg.cos_gain = v; break;
    case e::kQuad: enc.cfg.quad = static_cast<std::int16_t>(v); break;
    case e::kAmpMin: enc.cfg.amp_min = v; break;
    case e::kAmpMax: enc.cfg.amp_max = v; break;
    default: break;
  }
}

std::uint16_t FpgaModel::Impl::read_pwm(std::uint16_t off) {
  namespace w = r::pwm;
  if (!stepping()) pwm_idle_catch_up();
  switch (off) {
    case w::kCtrl: return pwm.ctrl;
    case w::kTop: return pwm.top;
    case w::kDeadtime: return pwm.deadtime;
    case w::kDuty: return static_cast<std::uint16_t>(pwm.duty);
    case w::kWatchdog: return pwm.watchdog;
    case w::kStatus: return static_cast<std::uint16_t>((pwm.fault_latched ? 1u : 0u) | (pwm.wd_tripped ? 2u : 0u));
    case w::kPeriodCount: return pwm.period_count;
    default: return 0;
  }
}

void FpgaModel::Impl::write_pwm(std::uint16_t off, std::uint16_t v) {
  namespace w = r::pwm;
  if (!stepping()) pwm_idle_catch_up();
  switch (off) {
    case w::kCtrl: {
      const bool was = pwm.enable();
      pwm.ctrl = static_cast<std::uint16_t>(v & 1u);
      if (was && !pwm.enable()) pwm_turn_off_at(now);
      break;
    }
    case w::kCmd:
      if (v & 1u) {
        if (!plant.over_current()) pwm.fault_latched = false;
        pwm.wd_tripped = false;
        pwm.wd_count = 0;
      }
      break;
    case w::kTop: pwm.top = v; break;
    case w::kDeadtime: pwm.deadtime = static_cast<std::uint16_t>(v & 0xFFu); break;
    case w::kDuty:
      pwm.duty = static_cast<std::int16_t>(v);
      pwm.wd_count = 0;
      break;
    case w::kWatchdog: pwm.watchdog = static_cast<std::uint16_t>(v & 0xFFu); break;
    default: break;
  }
}

FpgaModel::FpgaModel(Plant& plant, const FpgaModelConfig& config) : impl_(std::make_unique<Impl>(plant, config)) {}
FpgaModel::~FpgaModel() = default;

std::uint16_t FpgaModel::read(std::uint16_t addr) {
  const std::uint16_t v = impl_->read(addr);
  impl_->fault_edge();  // a read of an enc register may take a (lazy) conversion
  return v;
}
void FpgaModel::write(std::uint16_t addr, std::uint16_t value) {
  impl_->write(addr, value);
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
  if ((pt.baud & 0xFFFFFFu) == 0 || text.empty()) return;  // the receiver is stopped: lost
  m.queue_bytes(pt, reinterpret_cast<const std::uint8_t*>(text.data()), text.size(), start, bit);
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
