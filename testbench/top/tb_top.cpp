// Verilator testbench of the FPGA top nf_top, driven only through its pins: the DSP's EMIF as the
// bus master of the pin contract (docs/fpga-flow.md "The top"), sensor lines bit by bit
// (sim::UartLine with sim::encode_fog_frame), a model of the dual SPI ADC, the H-bridge gates
// and the watchdog. What it checks, each against an independent prediction:
//   - sys.id / version, the reset value of every rw and rws register of rtl/top/regmap.json (read
//     with nlohmann-json, so the map and the hardware are compared, not the generated header with
//     itself), wo / wp registers read as 0, scratch write / read (--samples accesses), sys.time;
//   - a FOG frame on fog_rxd_i read back through uart_fog.frame_data with first / last bits and
//     frame_time (the start bit's microsecond, within the receiver's sampling delay), one pop per
//     read however long the strobe, and the fog interrupt (status, enable, irq_o, w1c clear);
//     four frames with nobody reading: three kept intact, the fourth dropped whole and counted;
//   - a byte on host_rxd_i through uart_host.rx_data and byte_time;
//   - bytes written to tx.data come out of host_txd_o (decoded by the refmodel's UartRx);
//   - ADC: a known sin/cos sequence (with an index mark) through the SPI model; enc.position,
//     phase, magnitude, index_position and status as nf::ref::encoder::EncoderInterp predicts;
//   - PWM: the gate clocks of a steady period as nf::ref::pwm::PwmPeriod predicts, for a positive
//     and a negative duty; never both switches of a leg on (every clock of the run);
//   - the watchdog: a wrong kick is ignored, expiry forces the gates off and shows on
//     wdog_expired_o and sys.wdog_status; the w1c clear works only after a kick.
//
//   tb_top [--seed N] [--samples N] [--trace FILE.fst [--trace-from CYCLE]] [--quiet]

#include <Vnf_top.h>

#include <nlohmann/json.hpp>

#include <array>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "dsp/hal/registers.hpp"
#include "refmodel/encoder/encoder_interp.hpp"
#include "refmodel/motor/pwm.hpp"
#include "refmodel/serial/baud_gen.hpp"
#include "refmodel/serial/frame_profile.hpp"
#include "refmodel/top/watchdog.hpp"
#include "refmodel/serial/uart_rx.hpp"
#include "sim/register_file.hpp"
#include "sim/sensor_frames.hpp"
#include "sim/uart_line.hpp"
#include "testbench/common/options.hpp"
#include "testbench/common/rng.hpp"
#include "testbench/common/scoreboard.hpp"
#include "testbench/common/testbench.hpp"

#ifndef NF_REGMAP_JSON
#error "NF_REGMAP_JSON (the path of rtl/top/regmap.json) must be defined"
#endif

namespace {

constexpr double kClock = 100e6;
constexpr int kClkPerUs = nf::ref::top::Consts::kClkPerUs;

// Register addresses and fields by name from the generated header (rtl/top/regmap.json); the
// reset-value check below walks the json itself.
namespace g = nf::dsp::hal::reg;
using nf::sim::regfile::place;
namespace reg {
constexpr std::uint16_t kId = g::sys::addr(g::sys::kId), kVersion = g::sys::addr(g::sys::kVersion);
constexpr std::uint16_t kScratch = g::sys::addr(g::sys::kScratch), kTimeLo = g::sys::addr(g::sys::kTimeLo);
constexpr std::uint16_t kIrqStatus = g::sys::addr(g::sys::kIrqStatus), kIrqEnable = g::sys::addr(g::sys::kIrqEnable);
constexpr std::uint16_t kIrqRaw = g::sys::addr(g::sys::kIrqRaw), kWdogTimeout = g::sys::addr(g::sys::kWdogTimeout);
constexpr std::uint16_t kWdogKick = g::sys::addr(g::sys::kWdogKick), kWdogStatus = g::sys::addr(g::sys::kWdogStatus);
using Port = g::uart::Port;
constexpr std::uint16_t uart(Port p, std::uint16_t offset) { return g::uart::addr(p, offset); }
constexpr std::uint16_t kTxCtrl = g::tx::addr(g::tx::kCtrl), kTxBaud = g::tx::addr(g::tx::kBaudLo);
constexpr std::uint16_t kTxData = g::tx::addr(g::tx::kData), kTxStatus = g::tx::addr(g::tx::kStatus);
constexpr std::uint16_t kEncCtrl = g::enc::addr(g::enc::kCtrl), kEncPeriod = g::enc::addr(g::enc::kAdcPeriod);
constexpr std::uint16_t kEncAmpMin = g::enc::addr(g::enc::kAmpMin), kEncAmpMax = g::enc::addr(g::enc::kAmpMax);
constexpr std::uint16_t kEncPosition = g::enc::addr(g::enc::kPositionLo), kEncPhase = g::enc::addr(g::enc::kPhase);
constexpr std::uint16_t kEncMagnitude = g::enc::addr(g::enc::kMagnitude);
constexpr std::uint16_t kEncIndexPos = g::enc::addr(g::enc::kIndexPositionLo);
constexpr std::uint16_t kEncStatus = g::enc::addr(g::enc::kStatus);
constexpr std::uint16_t kPwmCtrl = g::pwm::addr(g::pwm::kCtrl), kPwmTop = g::pwm::addr(g::pwm::kTop);
constexpr std::uint16_t kPwmDeadtime = g::pwm::addr(g::pwm::kDeadtime), kPwmDuty = g::pwm::addr(g::pwm::kDuty);
constexpr std::uint16_t kPwmStatus = g::pwm::addr(g::pwm::kStatus);
}  // namespace reg

constexpr std::uint16_t kIrqFog = g::sys::irq_status::kFog, kIrqPwmPeriod = g::sys::irq_status::kPwmPeriod;
constexpr std::uint16_t kIrqFault = g::sys::irq_status::kFault;
// tx.status with the transmit FIFO empty: every place free, nothing on the line.
constexpr std::int64_t tx_status_empty() {
  namespace f = g::tx::status;
  return f::kEmpty | place(nf::ref::top::Consts::kTxFifoBytes, f::kFreeMask, f::kFreeShift);
}
// A frame_data word as the frame FIFO gives it: valid, first and last flags, the byte.
constexpr std::int64_t frame_word(std::uint8_t byte, bool first, bool last) {
  namespace f = g::uart::frame_data;
  return f::kValid | (first ? f::kFirst : 0) | (last ? f::kLast : 0) | place(byte, f::kDataMask, f::kDataShift);
}

// The dual SPI ADC as the pin contract describes it: both channels sampled at the fall of cs_n,
// bit 15 first on sdo at once, the next bit at each falling sclk edge.
class AdcModel {
 public:
  void set_sequence(std::vector<nf::ref::encoder::Sample> s) {
    seq_ = std::move(s);
    next_ = 0;
    done_ = 0;
  }
  // After a clock edge, with the pins the FPGA drives now.
  void observe(bool cs_n, bool sclk) {
    if (cs_prev_ && !cs_n) {  // conversion start: take the next pair
      cur_ = next_ < seq_.size() ? seq_[next_] : nf::ref::encoder::Sample{};
      ++next_;
      bit_ = 15;
    } else if (!cs_n && sclk_prev_ && !sclk) {
      if (bit_ > 0) --bit_;
    } else if (!cs_prev_ && cs_n) {
      ++done_;
      // The index level for the next conversion: stable for a whole period before its start.
      index_ = next_ < seq_.size() && seq_[next_].index;
    }
    cs_prev_ = cs_n;
    sclk_prev_ = sclk;
  }
  bool sdo_a() const { return (static_cast<std::uint16_t>(cur_.sin) >> bit_) & 1u; }
  bool sdo_b() const { return (static_cast<std::uint16_t>(cur_.cos) >> bit_) & 1u; }
  bool index() const { return index_; }
  std::size_t started() const { return next_; }
  std::size_t done() const { return done_; }
  const std::vector<nf::ref::encoder::Sample>& sequence() const { return seq_; }

 private:
  std::vector<nf::ref::encoder::Sample> seq_;
  std::size_t next_ = 0, done_ = 0;
  nf::ref::encoder::Sample cur_{};
  int bit_ = 15;
  bool cs_prev_ = true, sclk_prev_ = false, index_ = false;
};

class TopBench {
 public:
  TopBench(const nf::tb::Options& opt, int argc, char** argv)
      : opt_(opt),
        tb_(opt, argc, argv),
        sb_("nf_top", opt.inject_mismatch),
        rng_(opt.seed),
        fog_line_(line_config(nf::ref::kFogProfile.baud), opt.seed + 1),
        host_line_(line_config(115200), opt.seed + 2) {
    for (const char* p : {"id",
                          "reset_values",
                          "scratch",
                          "time",
                          "wait_seen",
                          "long_strobe_one_pop",
                          "fog_frame",
                          "frame_time",
                          "frame_dropped_whole",
                          "irq_fog",
                          "irq_pwm_period",
                          "host_byte",
                          "tx_bytes",
                          "adc_position",
                          "index",
                          "pwm_positive",
                          "pwm_negative",
                          "wdog_wrong_kick",
                          "wdog_expired",
                          "wdog_clear_needs_kick",
                          "wdog_recover"}) {
      sb_.declare(p);
    }
    auto& d = tb_.dut();
    d.emif_ce_ni = 1;
    d.emif_oe_ni = 1;
    d.emif_we_ni = 1;
    d.emif_a_i = 0;
    d.emif_d_i = 0;
    d.fog_rxd_i = d.incl_rxd_i = d.compass_rxd_i = d.gps_rxd_i = d.spare_rxd_i = d.host_rxd_i = 1;
    d.adc_sdo_a_i = d.adc_sdo_b_i = 0;
    d.enc_index_i = 0;
    d.motor_fault_ni = 1;
    tb_.reset(4);
    reset_cycle_ = tb_.cycle();
  }

  static nf::sim::UartLineConfig line_config(double baud) {
    nf::sim::UartLineConfig c;
    c.clock_hz = kClock;
    c.baud = baud;
    return c;
  }

  // ---- One clock, with every pin model ---------------------------------------------------------

  void step() {
    auto& d = tb_.dut();
    d.fog_rxd_i = fog_line_.next();
    d.host_rxd_i = host_line_.next();
    d.adc_sdo_a_i = adc_.sdo_a();
    d.adc_sdo_b_i = adc_.sdo_b();
    d.enc_index_i = adc_.index();
    tb_.tick();
    adc_.observe(d.adc_cs_no, d.adc_sclk_o);
    const auto& o = tx_rx_.tick(d.host_txd_o, 0, tx_cfg_);
    if (o.valid) tx_bytes_.push_back(o.data);
    // Never both switches of one leg on, every clock.
    sb_.check(tb_.cycle(), 0, [] { return std::string("gates"); },
              {{"a_both_on", d.pwm_ah_o && d.pwm_al_o, 0}, {"b_both_on", d.pwm_bh_o && d.pwm_bl_o, 0}});
    if (count_gates_) {
      a_.high += d.pwm_ah_o;
      a_.low += d.pwm_al_o;
      a_.off += !d.pwm_ah_o && !d.pwm_al_o;
      b_.high += d.pwm_bh_o;
      b_.low += d.pwm_bl_o;
      b_.off += !d.pwm_bh_o && !d.pwm_bl_o;
    }
  }
  void run(std::uint64_t n) {
    for (std::uint64_t i = 0; i < n; ++i) step();
  }

  // ---- The bus master of the pin contract ----------------------------------------------------------

  // drive a/d, ce_n = 0, strobe = 0; wait 6 clocks; wait until wait_o == 0; (read: sample d_o);
  // [hold the strobe `hold` clocks more]; strobe = 1, ce_n = 1; 3 clocks idle.
  std::uint16_t access(bool write, std::uint16_t addr, std::uint16_t data, unsigned hold = 0) {
    auto& d = tb_.dut();
    d.emif_a_i = addr;
    d.emif_d_i = write ? data : 0;
    d.emif_ce_ni = 0;
    (write ? d.emif_we_ni : d.emif_oe_ni) = 0;
    bool wait_seen = false;
    for (int i = 0; i < 6; ++i) {
      step();
      wait_seen = wait_seen || d.emif_wait_o;
    }
    unsigned guard = 0;
    while (d.emif_wait_o && guard < 1000) {
      step();
      ++guard;
    }
    sb_.check(
        tb_.cycle(), accesses_, [&] { return describe(write, addr, data); },
        {{"wait_released", d.emif_wait_o, 0}, {"wait_raised", wait_seen, 1}, {"d_oe", d.emif_d_oe_o, write ? 0 : 1}});
    sb_.cover("wait_seen", wait_seen);
    std::uint16_t v = d.emif_d_o;
    for (unsigned i = 0; i < hold; ++i) {
      step();
      if (!write) {
        sb_.check(tb_.cycle(), accesses_, [&] { return describe(write, addr, data) + " (held)"; },
                  {{"d_held", d.emif_d_o, v}, {"d_oe_held", d.emif_d_oe_o, 1}});
      }
    }
    d.emif_oe_ni = 1;
    d.emif_we_ni = 1;
    d.emif_ce_ni = 1;
    d.eval();
    sb_.check(tb_.cycle(), accesses_, [&] { return describe(write, addr, data) + " (end)"; },
              {{"d_oe_released", d.emif_d_oe_o, 0}});
    run(3);
    ++accesses_;
    return v;
  }
  std::uint16_t read(std::uint16_t addr, unsigned hold = 0) { return access(false, addr, 0, hold); }
  void write(std::uint16_t addr, std::uint16_t v) { access(true, addr, v); }
  std::uint32_t read32(std::uint16_t addr) {
    const std::uint32_t lo = read(addr);
    return lo | (static_cast<std::uint32_t>(read(addr + 1)) << 16);
  }
  void write32(std::uint16_t addr, std::uint32_t v) {
    write(addr, static_cast<std::uint16_t>(v));
    write(addr + 1, static_cast<std::uint16_t>(v >> 16));
  }
  static std::string describe(bool write, std::uint16_t addr, std::uint16_t data) {
    std::ostringstream s;
    s << (write ? "write 0x" : "read 0x") << std::hex << addr;
    if (write) s << " <- 0x" << data;
    return s.str();
  }

  void expect(const char* what, std::int64_t actual, std::int64_t predicted) {
    sb_.check(tb_.cycle(), accesses_, [what] { return std::string(what); }, {{what, actual, predicted}});
  }
  // A value known only within [lo, hi] (the receiver's sampling delay): a mismatch shows lo.
  void expect_within(const char* what, std::int64_t actual, std::int64_t lo, std::int64_t hi) {
    expect(what, actual, actual >= lo && actual <= hi ? actual : lo);
  }
  // The microsecond count at clock c as nf_timebase counts it (it starts when reset ends).
  std::int64_t us_at(double c) const { return static_cast<std::int64_t>(std::floor((c - reset_cycle_) / kClkPerUs)); }

  // ---- The cases ----------------------------------------------------------------------------------------

  void identity() {
    expect("sys.id", read(reg::kId), g::sys::kIdReset);
    expect("sys.version", read(reg::kVersion), g::sys::kVersionReset);
    auto& d = tb_.dut();
    expect("irq_o at reset", d.irq_o, 0);
    expect("wdog_expired_o at reset", d.wdog_expired_o, 0);
    expect("host_txd_o idle", d.host_txd_o, 1);
    expect("adc_cs_no idle", d.adc_cs_no, 1);
    // Only the PWM period (its counter runs from reset) has set a status bit.
    expect("irq_status at reset", read(reg::kIrqStatus) & ~kIrqPwmPeriod, 0);
    sb_.cover("id");
  }

  // Every rw / rws register of the map reads its reset value; wo and wp registers read 0.
  void reset_values() {
    std::ifstream f(NF_REGMAP_JSON);
    const auto map = nlohmann::json::parse(f);
    int n = 0;
    for (const auto& b : map.at("blocks")) {
      const unsigned base = std::stoul(b.at("base").get<std::string>(), nullptr, 16);
      const int count = b.value("count", 1);
      const unsigned stride = b.contains("stride") ? std::stoul(b.at("stride").get<std::string>(), nullptr, 16) : 0;
      for (int i = 0; i < count; ++i) {
        for (const auto& r : b.at("registers")) {
          const std::string acc = r.at("access");
          const auto addr = static_cast<std::uint16_t>(base + i * stride +
                                                       std::stoul(r.at("offset").get<std::string>(), nullptr, 16));
          const int width = r.value("width", 16);
          if (acc == "rw" || acc == "rws") {
            const std::uint32_t reset = std::stoul(r.at("reset").get<std::string>(), nullptr, 16);
            const std::string name = b.at("name").get<std::string>() + "." + r.at("name").get<std::string>();
            const std::uint32_t v = width == 32 ? read32(addr) : read(addr);
            sb_.check(tb_.cycle(), accesses_, [name, i] { return "reset value of " + name + " #" + std::to_string(i); },
                      {{"reset_value", v, reset}});
            ++n;
          } else if (acc == "wo" || acc == "wp") {
            expect("write-only reads 0", read(addr), 0);
          }
        }
      }
    }
    sb_.cover("reset_values", n > 0);
    if (!opt_.quiet) std::cout << "nf_top: reset values of " << n << " rw/rws registers checked\n";
  }

  void scratch(std::uint64_t n) {
    for (std::uint64_t i = 0; i < n; ++i) {
      const auto v = static_cast<std::uint16_t>(rng_.next());
      write(reg::kScratch, v);
      expect("sys.scratch", read(reg::kScratch), v);
    }
    sb_.cover("scratch", n > 0);
  }

  void time() {
    const double c0 = static_cast<double>(tb_.cycle());
    const std::uint32_t t = read32(reg::kTimeLo);
    const double c1 = static_cast<double>(tb_.cycle());
    expect_within("sys.time", t, us_at(c0), us_at(c1));
    run(100000);  // 1 ms
    const std::uint32_t t2 = read32(reg::kTimeLo);
    expect_within("sys.time after 1 ms", static_cast<std::int64_t>(t2) - t, 999, 1001);
    sb_.cover("time");
  }

  // A FOG frame bit by bit on fog_rxd_i, read back word by word with its time.
  void fog_frame() {
    const auto& p = nf::ref::kFogProfile;
    namespace u = g::uart;
    namespace fc = u::frame_cfg;
    const auto inst = reg::Port::kFog;
    write32(reg::uart(inst, u::kBaudLo), nf::ref::serial::baud_increment(p.baud, kClock));
    write32(reg::uart(inst, u::kSyncLo), p.sync[0] | (p.sync[1] << 8));  // first byte in bits 7:0
    write(reg::uart(inst, u::kFrameCfg),
          static_cast<std::uint16_t>(place(p.sync_len, fc::kSyncLenMask, fc::kSyncLenShift) |
                                     place(p.frame_len, fc::kFrameLenMask, fc::kFrameLenShift) |
                                     place(static_cast<unsigned>(p.checksum), fc::kChecksumMask, fc::kChecksumShift)));
    write(reg::uart(inst, u::kChecksumFrom), p.checksum_from);
    write(reg::uart(inst, u::kCtrl), u::ctrl::kFrameEn);  // 8N1, frame mode
    write(reg::kIrqEnable, kIrqFog);
    write(reg::kIrqStatus, 0xFFFF);  // every bit: clear them all

    nf::sim::FogFrameValues fv;
    fv.rate_radps = 1.234e-4;
    fv.counter = 42;
    const auto frame = nf::sim::encode_fog_frame(fv);
    fog_line_.idle(3.0);
    const double start = fog_line_.queued_until();
    for (auto b : frame) fog_line_.send(b);
    const double end = fog_line_.queued_until();
    // Until the line is done, plus the frame assembler's time.
    while (static_cast<double>(tb_.cycle()) < end + 2000) step();

    auto& d = tb_.dut();
    expect("irq_o after the frame", d.irq_o, 1);
    sb_.cover("irq_fog", d.irq_o);
    expect("irq_status fog", read(reg::kIrqStatus) & kIrqFog, kIrqFog);
    expect("frame_fifo_count", read(reg::uart(inst, u::kFrameFifoCount)), p.frame_len);
    expect("cnt_good", read32(reg::uart(inst, u::kCntGoodLo)), 1);
    expect("status.frame_valid", read(reg::uart(inst, u::kStatus)) & u::status::kFrameValid, u::status::kFrameValid);
    for (std::size_t i = 0; i < frame.size(); ++i) {
      // The first word with a strobe held 40 clocks more: still one pop.
      const std::uint16_t w = read(reg::uart(inst, u::kFrameData), i == 0 ? 40 : 0);
      const std::int64_t predicted = frame_word(frame[i], i == 0, i + 1 == frame.size());
      sb_.check(tb_.cycle(), i, [i] { return "frame_data word " + std::to_string(i); }, {{"frame_word", w, predicted}});
      if (i == 0) {
        const std::uint32_t t = read32(reg::uart(inst, u::kFrameTimeLo));
        // Latched at tick 1 of the start bit: after the 2-flop synchronizer, within one 16x tick.
        const double tick = kClock / (p.baud * 16.0);
        expect_within("frame_time", t, us_at(start), us_at(start + 3 + 2 * tick));
        sb_.cover("frame_time");
      }
    }
    sb_.cover("long_strobe_one_pop");
    expect("frame_data empty", read(reg::uart(inst, u::kFrameData)), 0);
    sb_.cover("fog_frame");
    write(reg::kIrqStatus, kIrqFog);
    expect("irq_status fog cleared", read(reg::kIrqStatus) & kIrqFog, 0);
    expect("irq_o after clear", d.irq_o, 0);
    write(reg::kIrqEnable, 0);
  }

  // Four frames in a row with nobody reading: the FIFO (64 words) holds three, the fourth is
  // dropped whole and counted; the three read back intact, in order.
  void frame_overflow() {
    namespace u = g::uart;
    const auto& p = nf::ref::kFogProfile;
    const auto inst = reg::Port::kFog;
    std::vector<std::array<std::uint8_t, nf::ref::kFogProfile.frame_len>> frames;
    for (int k = 0; k < 4; ++k) {
      nf::sim::FogFrameValues fv;
      fv.rate_radps = 1e-5 * k;
      fv.counter = static_cast<std::uint8_t>(100 + k);
      frames.push_back(nf::sim::encode_fog_frame(fv));
      fog_line_.idle(2.0);
      for (auto b : frames.back()) fog_line_.send(b);
    }
    while (static_cast<double>(tb_.cycle()) < fog_line_.queued_until() + 2000) step();
    expect("frame_drop_count", read(reg::uart(inst, u::kFrameDropCount)), 1);
    expect("status.frame_overflow", read(reg::uart(inst, u::kStatus)) & u::status::kFrameOverflow,
           u::status::kFrameOverflow);
    expect("frame_fifo_count full", read(reg::uart(inst, u::kFrameFifoCount)), 3 * p.frame_len);
    for (int k = 0; k < 3; ++k) {
      for (std::size_t i = 0; i < p.frame_len; ++i) {
        const std::uint16_t w = read(reg::uart(inst, u::kFrameData));
        const std::int64_t predicted = frame_word(frames[k][i], i == 0, i + 1 == p.frame_len);
        sb_.check(tb_.cycle(), i, [k, i] { return "kept frame " + std::to_string(k) + " word " + std::to_string(i); },
                  {{"frame_word", w, predicted}});
      }
    }
    expect("frame_data empty after the kept frames", read(reg::uart(inst, u::kFrameData)), 0);
    write(reg::uart(inst, u::kCmd), u::cmd::kClearFrameOverflow);
    expect("status.frame_overflow cleared", read(reg::uart(inst, u::kStatus)) & u::status::kFrameOverflow, 0);
    sb_.cover("frame_dropped_whole");
  }

  void pwm_period_irq() {
    write(reg::kIrqStatus, kIrqPwmPeriod);
    write(reg::kIrqEnable, kIrqPwmPeriod);
    // top = 2500 at reset: a period is 5000 clocks.
    unsigned n = 0;
    while (!tb_.dut().irq_o && n < 6000) {
      step();
      ++n;
    }
    expect("irq_o on a PWM period", tb_.dut().irq_o, 1);
    expect("irq_status pwm_period", read(reg::kIrqStatus) & kIrqPwmPeriod, kIrqPwmPeriod);
    write(reg::kIrqEnable, 0);
    run(2);
    expect("irq_o disabled", tb_.dut().irq_o, 0);
    write(reg::kIrqStatus, kIrqPwmPeriod);
    sb_.cover("irq_pwm_period", n < 6000);
  }

  void host_byte() {
    namespace u = g::uart;
    const auto inst = reg::Port::kHost;
    write32(reg::uart(inst, u::kBaudLo), nf::ref::serial::baud_increment(115200, kClock));
    write(reg::uart(inst, u::kCtrl), 0);  // 8N1, byte mode
    host_line_.idle(2.0);
    const double start = host_line_.queued_until();
    host_line_.send(0x5A);
    while (static_cast<double>(tb_.cycle()) < host_line_.queued_until() + 200) step();
    const std::uint16_t w = read(reg::uart(inst, u::kRxData));
    const auto predicted =
        static_cast<std::uint16_t>(u::rx_data::kValid | place(0x5A, u::rx_data::kDataMask, u::rx_data::kDataShift));
    expect("rx_data", w, predicted);
    const double tick = kClock / (115200.0 * 16.0);
    expect_within("byte_time", read32(reg::uart(inst, u::kByteTimeLo)), us_at(start), us_at(start + 3 + 2 * tick));
    expect("rx_data empty", read(reg::uart(inst, u::kRxData)), 0);
    sb_.cover("host_byte", w == predicted);
  }

  void tx_bytes() {
    tx_cfg_ = nf::ref::serial::UartConfig{nf::ref::serial::baud_increment(115200, kClock), 0, false};
    write32(reg::kTxBaud, tx_cfg_.baud_inc);
    write(reg::kTxCtrl, 0);
    expect("tx.status idle", read(reg::kTxStatus), tx_status_empty());
    const std::string msg = "$HEHDT,1*";
    tx_bytes_.clear();
    for (char c : msg) write(reg::kTxData, static_cast<std::uint8_t>(c));
    run(static_cast<std::uint64_t>(msg.size() * 10.5 * kClock / 115200.0));
    expect("tx bytes received", static_cast<std::int64_t>(tx_bytes_.size()), static_cast<std::int64_t>(msg.size()));
    for (std::size_t i = 0; i < msg.size(); ++i) {
      sb_.check(tb_.cycle(), i, [i] { return "tx byte " + std::to_string(i); },
                {{"tx_byte", i < tx_bytes_.size() ? tx_bytes_[i] : -1, static_cast<std::uint8_t>(msg[i])}});
    }
    expect("tx.status empty", read(reg::kTxStatus), tx_status_empty());
    sb_.cover("tx_bytes", tx_bytes_.size() == msg.size());
  }

  void adc() {
    // A vector turning by 3000/65536 of a period per sample at amplitude 12000, over two periods,
    // with the index mark on samples 20..22; the window [8000, 16000] holds it.
    std::vector<nf::ref::encoder::Sample> seq;
    const int n = 48;
    for (int k = 0; k < n; ++k) {
      const double ph = 2.0 * M_PI * (1000.0 + 3000.0 * k) / 65536.0;
      nf::ref::encoder::Sample s;
      s.sin = static_cast<std::int16_t>(std::lround(12000.0 * std::sin(ph)));
      s.cos = static_cast<std::int16_t>(std::lround(12000.0 * std::cos(ph)));
      s.index = k >= 20 && k <= 22;
      seq.push_back(s);
    }
    adc_.set_sequence(seq);
    write(reg::kEncAmpMin, 8000);
    write(reg::kEncAmpMax, 16000);
    write(reg::kEncPeriod, 200);
    write(reg::kEncCtrl, g::enc::ctrl::kAdcEn);
    while (adc_.started() < static_cast<std::size_t>(n)) step();
    write(reg::kEncCtrl, 0);
    run(400);  // the last conversion, the interpolator's latency
    const std::size_t got = adc_.done();

    nf::ref::encoder::EncoderInterp model;
    nf::ref::encoder::Input in;
    in.valid = true;
    in.cfg.amp_min = 8000;
    in.cfg.amp_max = 16000;
    nf::ref::encoder::Result r;
    for (std::size_t k = 0; k < got; ++k) {
      in.sample = k < seq.size() ? seq[k] : nf::ref::encoder::Sample{};
      r = model.step(in);
    }
    const bool amp_now = r.out.magnitude < in.cfg.amp_min || r.out.magnitude > in.cfg.amp_max;
    const auto pos = static_cast<std::int32_t>(read32(reg::kEncPosition));
    expect("enc.position", pos, r.out.position);
    expect("enc.phase", read(reg::kEncPhase), r.out.phase);
    expect("enc.magnitude", read(reg::kEncMagnitude), r.out.magnitude);
    expect("enc.index_position", static_cast<std::int32_t>(read32(reg::kEncIndexPos)), r.out.index_position);
    const std::uint16_t st = read(reg::kEncStatus);
    namespace es = g::enc::status;
    using nf::sim::regfile::field;
    expect("enc.status.index_seen", (st & es::kIndexSeen) != 0, r.out.index_seen);
    expect("enc.status.fault_amplitude", (st & es::kFaultAmplitude) != 0, r.out.fault_amplitude);
    expect("enc.status.fault_overspeed", (st & es::kFaultOverspeed) != 0, r.out.fault_overspeed);
    expect("enc.status.amplitude_now", (st & es::kAmplitudeNow) != 0, amp_now);
    expect("enc.status.sample_count", field(st, es::kSampleCountMask, es::kSampleCountShift),
           got & (es::kSampleCountMask >> es::kSampleCountShift));  // counted modulo the field
    sb_.cover("adc_position", got >= static_cast<std::size_t>(n) && r.out.position > 65536);
    sb_.cover("index", r.out.index_seen);
  }

  // The gates over one steady period against the period model.
  void pwm_duty(std::int16_t duty, const char* point) {
    const std::uint16_t top = 200;
    const std::uint8_t dead = 10;
    write(reg::kPwmTop, top);
    write(reg::kPwmDeadtime, dead);
    write(reg::kPwmCtrl, g::pwm::ctrl::kEnable);
    write(reg::kPwmDuty, static_cast<std::uint16_t>(duty));
    // The new top and duty take effect at the next period start: up to one period of the reset
    // top (2500) away; then two whole periods.
    run(2 * 2500 + 2 * 2 * top);
    // Any window of one period length sees the same clocks of each state in a steady period.
    a_ = b_ = nf::ref::pwm::LegCounts{};
    count_gates_ = true;
    run(2 * top);
    count_gates_ = false;
    nf::ref::pwm::PwmPeriod model;
    model.run(duty, top, dead);
    const auto pat = model.run(duty, top, dead);
    const auto ea = nf::ref::pwm::counts(pat.a, 0, pat.clocks);
    const auto eb = nf::ref::pwm::counts(pat.b, 0, pat.clocks);
    sb_.check(tb_.cycle(), 0, [duty] { return "pwm duty " + std::to_string(duty); },
              {{"a_high", a_.high, ea.high},
               {"a_low", a_.low, ea.low},
               {"a_off", a_.off, ea.off},
               {"b_high", b_.high, eb.high},
               {"b_low", b_.low, eb.low},
               {"b_off", b_.off, eb.off}});
    sb_.cover(point, (duty > 0 ? a_.high : b_.high) > 0);
  }

  void watchdog() {
    constexpr std::uint16_t kKick = nf::ref::top::Watchdog::kKickValue;
    constexpr std::uint16_t kExpired = g::sys::wdog_status::kExpired;
    auto& d = tb_.dut();
    write(reg::kWdogTimeout, 1);  // 1 ms
    write(reg::kWdogKick, kKick);
    run(50000);
    write(reg::kWdogKick, 0x1234);  // ignored
    run(40000);
    expect("wdog_expired_o before the timeout", d.wdog_expired_o, 0);
    sb_.cover("wdog_wrong_kick", !d.wdog_expired_o);
    run(12000);  // past 1 ms since the good kick
    expect("wdog_expired_o", d.wdog_expired_o, 1);
    a_ = b_ = nf::ref::pwm::LegCounts{};
    count_gates_ = true;
    run(400);
    count_gates_ = false;
    expect("gates off while expired", a_.high + a_.low + b_.high + b_.low, 0);
    expect("sys.wdog_status", read(reg::kWdogStatus), kExpired);
    expect("irq_raw fault", read(reg::kIrqRaw) & kIrqFault, kIrqFault);
    sb_.cover("wdog_expired", d.wdog_expired_o);
    write(reg::kWdogStatus, kExpired);  // no kick yet: stays set
    expect("sys.wdog_status without a kick", read(reg::kWdogStatus), kExpired);
    sb_.cover("wdog_clear_needs_kick", d.wdog_expired_o);
    write(reg::kWdogKick, kKick);
    write(reg::kWdogStatus, kExpired);
    expect("sys.wdog_status after kick and clear", read(reg::kWdogStatus), 0);
    write(reg::kWdogTimeout, 0);
    run(1000);
    a_ = b_ = nf::ref::pwm::LegCounts{};
    count_gates_ = true;
    run(400);
    count_gates_ = false;
    expect("wdog_expired_o after recovery", d.wdog_expired_o, 0);
    sb_.cover("wdog_recover", a_.high + b_.high > 0);
    expect("pwm.status", read(reg::kPwmStatus), 0);
  }

  int finish() {
    if (!opt_.quiet) {
      std::cout << "nf_top: " << tb_.cycle() << " cycles, " << accesses_ << " bus accesses, "
                << static_cast<std::uint64_t>(tb_.cycles_per_second()) << " cycles/s\n";
    }
    return sb_.verdict(std::cout);
  }

 private:
  nf::tb::Options opt_;
  nf::tb::Testbench<Vnf_top> tb_;
  nf::tb::Scoreboard sb_;
  nf::tb::Rng rng_;
  nf::sim::UartLine fog_line_, host_line_;
  AdcModel adc_;
  nf::ref::serial::UartRx tx_rx_;
  nf::ref::serial::UartConfig tx_cfg_{};
  std::vector<int> tx_bytes_;
  std::uint64_t reset_cycle_ = 0;
  std::uint64_t accesses_ = 0;
  bool count_gates_ = false;
  nf::ref::pwm::LegCounts a_, b_;
};

}  // namespace

int main(int argc, char** argv) {
  const nf::tb::Options opt = nf::tb::parse_options(argc, argv, "tb_top");
  TopBench b(opt, argc, argv);
  b.identity();
  b.reset_values();
  b.scratch(opt.samples ? opt.samples : 256);
  b.time();
  b.fog_frame();
  b.frame_overflow();
  b.pwm_period_irq();
  b.host_byte();
  b.tx_bytes();
  b.adc();
  b.pwm_duty(60, "pwm_positive");
  b.pwm_duty(-100, "pwm_negative");
  b.watchdog();
  return b.finish();
}
