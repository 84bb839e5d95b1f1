#pragma once
// The FPGA model's state and its blocks' behaviour (sim/fpga_model.hpp is the interface): one
// private header for sim/fpga_model*.cpp, each file one part of the top (the events and the
// interface, the PWM with the plant's clock and the watchdog, the encoder, the serial ports, the
// register-file hooks).

#include <algorithm>
#include <array>
#include <cstdint>
#include <deque>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "refmodel/encoder/encoder_interp.hpp"
#include "refmodel/top/irq.hpp"
#include "refmodel/top/watchdog.hpp"
#include "sim/fpga_model.hpp"
#include "sim/register_file.hpp"

namespace nf::sim {

namespace fpga_model_detail {

namespace ref = nf::ref;
namespace reg = nf::dsp::hal::reg;
using regfile::bit;
using regfile::field;
using regfile::Id;
using regfile::place;

inline constexpr std::uint64_t kNever = std::numeric_limits<std::uint64_t>::max();
inline constexpr int kPorts = reg::uart::kCount;
inline constexpr int kHostPort = static_cast<int>(reg::uart::Port::kHost);
// Each receive port's sys.irq_status field, by uart instance.
namespace irq = reg::sys::irq_status;
inline constexpr std::array<std::uint16_t, kPorts> kPortIrq{irq::kFog, irq::kIncl,  irq::kCompass,
                                                            irq::kGps, irq::kSpare, irq::kHost};
// The line flags as rx_data.flags holds them: {noise, break, parity error, framing error}.
inline constexpr std::uint8_t kFramingError = 1u, kParityError = 2u, kLineErrors = 7u;

// Events, in the order they are taken when they fall on the same clock.
enum class Ev : int { kNone = 0, kPwm, kPwmWatchdog, kTrip, kAdc, kFaultTime, kWdog, kTake, kLine, kTx };

// Receiver and transmitter rate: the 16x oversampling tick is f_clk * inc / 2^24.
inline double clocks_per_bit(std::uint32_t inc) { return 16.0 * 16777216.0 / static_cast<double>(inc); }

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

}  // namespace fpga_model_detail

using namespace fpga_model_detail;  // NOLINT: the model's own files only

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
  ref::top::Watchdog wdog;  // its contract: the kick and the expiry after a restart
  ref::top::Irq irq;        // its edge detector: the fault bit's event is the rising edge of any fault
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
  bool stepping_with(std::uint32_t irq_enable) const;
  bool stepping() const { return stepping_with(get(Id::kSysIrqEnable)); }
  // The motor at rest until `clk` (when not stepped, the plant lags behind).
  void sync_plant(std::uint64_t clk);
  // Idle periods on the grid up to now: counted, the watchdog counting, the legs off.
  void pwm_idle_catch_up();
  // The idle PWM watchdog's trip: the period start at which the count reaches cfg_watchdog.
  std::uint64_t pwm_idle_watchdog_clock() const;
  // Any fault source (rtl/top: fault_any, the fault bit's level).
  bool fault_any() const;
  void fault_edge();

  BridgeTiming timing() const { return BridgeTiming{cfg.clock_hz, cfg.bridge_substeps}; }

  void pwm_period_start();
  void run_current_period();
  // The gates forced off from `clk` inside the period being run: integrate it again.
  void pwm_turn_off_at(std::uint64_t clk);

  // ---- encoder
  void enc_sample_at(std::uint64_t clk);
  // Lazy conversions: the latest instant sampled once, the others counted.
  void enc_catch_up();

  // ---- serial receive
  void take_transmission(int port);
  void queue_bytes(int port, const std::uint8_t* data, std::size_t n, std::uint64_t start, double bit_clocks);
  // The clock of the port's next line event: its next byte (byte mode) or its burst's last byte and
  // the assembler's latency (frame mode).
  std::uint64_t line_event(int port) const;
  void line_deliver(int port);
  void receive_byte(int port, const LineByte& lb);
  // The frame assembler on whole bytes: ref::serial::scan_frames (nf_frame_asm's rules), the good
  // frames into the frame FIFO whole or dropped whole.
  void scan(int port);

  // ---- output UART
  void tx_start_next();
  void tx_done();

  // ---- watchdog (ref::top::Watchdog's contract, event by event)
  std::uint64_t wdog_clock() const;
  void wdog_expire();

  // ---- events
  std::uint64_t next_event(Ev& ev, int& which);
  void process(Ev ev, int which);
  void process_event(Ev ev, int which);

  // Advances to `deadline` or to the first clock whose events raise the line.
  bool wait(std::uint64_t deadline);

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

}  // namespace nf::sim
