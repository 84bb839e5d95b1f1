#include "dsp/hal/fpga.hpp"

#include <algorithm>

#include "refmodel/serial/baud_gen.hpp"

namespace nf::dsp::hal {
namespace {

constexpr std::uint16_t lo16(std::uint32_t v) { return static_cast<std::uint16_t>(v & 0xFFFFu); }
constexpr std::uint16_t hi16(std::uint32_t v) { return static_cast<std::uint16_t>(v >> 16); }

std::uint16_t put(std::uint32_t value, std::uint16_t mask, unsigned shift) {
  return static_cast<std::uint16_t>((value << shift) & mask);
}

}  // namespace

Fpga::Fpga(Bus& bus, double clock_hz) : bus_(bus), clock_hz_(clock_hz) {}

std::uint32_t Fpga::read32(std::uint16_t lo_addr) {
  const std::uint32_t lo = bus_.read(lo_addr);
  const std::uint32_t hi = bus_.read(static_cast<std::uint16_t>(lo_addr + 1));
  return lo | (hi << 16);
}

void Fpga::write32(std::uint16_t lo_addr, std::uint32_t value) {
  bus_.write(lo_addr, lo16(value));
  bus_.write(static_cast<std::uint16_t>(lo_addr + 1), hi16(value));
}

std::uint16_t Fpga::id() { return bus_.read(reg::sys::addr(reg::sys::kId)); }
std::uint16_t Fpga::version() { return bus_.read(reg::sys::addr(reg::sys::kVersion)); }

bool Fpga::scratch_test() {
  bool ok = true;
  for (std::uint16_t pattern : {std::uint16_t{0x5AA5}, std::uint16_t{0xA55A}}) {
    bus_.write(reg::sys::addr(reg::sys::kScratch), pattern);
    ok = ok && bus_.read(reg::sys::addr(reg::sys::kScratch)) == pattern;
  }
  bus_.write(reg::sys::addr(reg::sys::kScratch), 0);
  return ok;
}

std::uint32_t Fpga::time_us() { return read32(reg::sys::addr(reg::sys::kTimeLo)); }

std::uint16_t Fpga::irq_status() { return bus_.read(reg::sys::addr(reg::sys::kIrqStatus)); }
void Fpga::irq_ack(std::uint16_t bits) {
  if (bits != 0) bus_.write(reg::sys::addr(reg::sys::kIrqStatus), bits);
}
void Fpga::irq_enable(std::uint16_t mask) {
  irq_enable_ = mask;
  bus_.write(reg::sys::addr(reg::sys::kIrqEnable), mask);
}
void Fpga::irq_set_enabled(std::uint16_t bits, bool on) {
  const std::uint16_t m =
      on ? static_cast<std::uint16_t>(irq_enable_ | bits) : static_cast<std::uint16_t>(irq_enable_ & ~bits);
  if (m != irq_enable_) irq_enable(m);
}

void Fpga::configure_port(Port port, const PortConfig& c) {
  namespace u = reg::uart;
  // Receiver stopped while it is reprogrammed.
  write32(u::addr(port, u::kBaudLo), 0);
  std::uint16_t ctrl = put(c.parity, u::ctrl::kParityMask, u::ctrl::kParityShift);
  if (c.stop2) ctrl = static_cast<std::uint16_t>(ctrl | u::ctrl::kStop2);
  if (c.profile != nullptr) {
    const ref::FrameProfile& p = *c.profile;
    std::uint32_t sync = 0;
    for (std::size_t i = 0; i < p.sync_len; ++i) sync |= static_cast<std::uint32_t>(p.sync[i]) << (8 * i);
    write32(u::addr(port, u::kSyncLo), sync);
    bus_.write(u::addr(port, u::kFrameCfg),
               static_cast<std::uint16_t>(put(p.sync_len, u::frame_cfg::kSyncLenMask, u::frame_cfg::kSyncLenShift) |
                                          put(p.frame_len, u::frame_cfg::kFrameLenMask, u::frame_cfg::kFrameLenShift) |
                                          put(static_cast<std::uint32_t>(p.checksum), u::frame_cfg::kChecksumMask,
                                              u::frame_cfg::kChecksumShift)));
    bus_.write(u::addr(port, u::kChecksumFrom), p.checksum_from);
    ctrl = static_cast<std::uint16_t>(ctrl | u::ctrl::kFrameEn);
  }
  bus_.write(u::addr(port, u::kCtrl), ctrl);
  clear_port_sticky(port);
  write32(u::addr(port, u::kBaudLo), ref::serial::baud_increment(c.baud, clock_hz_));
}

void Fpga::configure_instrument_ports() {
  configure_port(Port::kFog, {ref::kFogProfile.baud, 0, false, &ref::kFogProfile});
  configure_port(Port::kIncl, {ref::kInclinometerProfile.baud, 0, false, &ref::kInclinometerProfile});
  configure_port(Port::kCompass, {19200, 0, false, nullptr});
  configure_port(Port::kGps, {9600, 0, false, nullptr});
  configure_port(Port::kSpare, {115200, 0, false, nullptr});
  configure_port(Port::kHost, {115200, 0, false, nullptr});
  configure_tx(115200);
}

std::optional<Frame> Fpga::pop_frame(Port port) {
  namespace u = reg::uart;
  const std::uint16_t data_addr = u::addr(port, u::kFrameData);
  Frame f;
  bool in_frame = false;
  for (;;) {
    const std::uint16_t w = bus_.read(data_addr);
    if ((w & u::frame_data::kValid) == 0) {
      // The FIFO holds whole frames: running dry inside one is a malformed frame.
      if (in_frame) ++malformed_frames_;
      return std::nullopt;
    }
    if ((w & u::frame_data::kFirst) != 0) {
      if (in_frame) ++malformed_frames_;  // a new frame began before the last one ended
      in_frame = true;
      f.size = 0;
      f.time_us = read32(u::addr(port, u::kFrameTimeLo));
    } else if (!in_frame) {
      ++malformed_frames_;  // a word outside any frame
      continue;
    }
    if (f.size == f.bytes.size()) {
      ++malformed_frames_;
      in_frame = false;
      continue;
    }
    f.bytes[f.size++] = static_cast<std::uint8_t>(w & u::frame_data::kDataMask);
    if ((w & u::frame_data::kLast) != 0) return f;
  }
}

std::optional<RxByte> Fpga::pop_byte(Port port) {
  namespace u = reg::uart;
  const std::uint16_t w = bus_.read(u::addr(port, u::kRxData));
  if ((w & u::rx_data::kValid) == 0) return std::nullopt;
  RxByte b;
  b.data = static_cast<std::uint8_t>(w & u::rx_data::kDataMask);
  b.flags = static_cast<std::uint8_t>((w & u::rx_data::kFlagsMask) >> u::rx_data::kFlagsShift);
  b.gap = (w & u::rx_data::kGap) != 0;
  return b;
}

std::size_t Fpga::pop_bytes(Port port, std::uint8_t* out, std::size_t max) {
  std::size_t n = 0;
  while (n < max) {
    const std::optional<RxByte> b = pop_byte(port);
    if (!b) break;
    if (b->flags != 0) {
      ++line_error_bytes_;
      continue;
    }
    out[n++] = b->data;
  }
  return n;
}

PortCounters Fpga::counters(Port port) {
  namespace u = reg::uart;
  PortCounters c;
  c.good = read32(u::addr(port, u::kCntGoodLo));
  c.checksum = read32(u::addr(port, u::kCntChecksumLo));
  c.skipped = read32(u::addr(port, u::kCntSkippedLo));
  c.overrun = read32(u::addr(port, u::kCntOverrunLo));
  c.line_err = read32(u::addr(port, u::kCntLineErrLo));
  c.overrun_count = bus_.read(u::addr(port, u::kOverrunCount));
  c.frame_drop_count = bus_.read(u::addr(port, u::kFrameDropCount));
  return c;
}

std::uint16_t Fpga::port_status(Port port) { return bus_.read(reg::uart::addr(port, reg::uart::kStatus)); }

void Fpga::clear_port_sticky(Port port) {
  bus_.write(reg::uart::addr(port, reg::uart::kCmd),
             static_cast<std::uint16_t>(reg::uart::cmd::kClearOverrun | reg::uart::cmd::kClearFrameOverflow));
}

void Fpga::configure_tx(std::uint32_t baud) {
  bus_.write(reg::tx::addr(reg::tx::kCtrl), 0);
  bus_.write(reg::tx::addr(reg::tx::kCmd), reg::tx::cmd::kClearDropped);
  write32(reg::tx::addr(reg::tx::kBaudLo), ref::serial::baud_increment(baud, clock_hz_));
}

void Fpga::write_tx(std::string_view text) {
  if (tx_pending() + text.size() > kTxQueueCapacity) {
    ++tx_dropped_;  // whole sentences only: a cut one would be a corrupt sentence on the line
    return;
  }
  if (tx_head_ > 0 && tx_head_ == tx_queue_.size()) {
    tx_queue_.clear();
    tx_head_ = 0;
  }
  tx_queue_.append(text.data(), text.size());
  flush_tx();
}

std::size_t Fpga::flush_tx() {
  if (tx_pending() == 0) return 0;
  const std::uint16_t st = bus_.read(reg::tx::addr(reg::tx::kStatus));
  const std::size_t free_places =
      static_cast<std::size_t>((st & reg::tx::status::kFreeMask) >> reg::tx::status::kFreeShift);
  const std::size_t n = std::min(free_places, tx_pending());
  for (std::size_t i = 0; i < n; ++i)
    bus_.write(reg::tx::addr(reg::tx::kData), static_cast<std::uint8_t>(tx_queue_[tx_head_ + i]));
  tx_head_ += n;
  if (tx_head_ == tx_queue_.size()) {
    tx_queue_.clear();
    tx_head_ = 0;
  } else if (tx_head_ > kTxQueueCapacity) {
    tx_queue_.erase(0, tx_head_);
    tx_head_ = 0;
  }
  return n;
}

void Fpga::configure_encoder(const EncoderConfig& c) {
  namespace e = reg::enc;
  bus_.write(e::addr(e::kAdcPeriod), c.adc_period);
  bus_.write(e::addr(e::kSinOffset), static_cast<std::uint16_t>(c.sin_offset));
  bus_.write(e::addr(e::kCosOffset), static_cast<std::uint16_t>(c.cos_offset));
  bus_.write(e::addr(e::kSinGain), c.sin_gain);
  bus_.write(e::addr(e::kCosGain), c.cos_gain);
  bus_.write(e::addr(e::kQuad), static_cast<std::uint16_t>(c.quad));
  bus_.write(e::addr(e::kAmpMin), c.amp_min);
  bus_.write(e::addr(e::kAmpMax), c.amp_max);
  bus_.write(e::addr(e::kCtrl), e::ctrl::kAdcEn);
  bus_.write(e::addr(e::kCmd), static_cast<std::uint16_t>(e::cmd::kStatClear | e::cmd::kFaultClear));
}

EncoderReading Fpga::read_encoder() {
  namespace e = reg::enc;
  EncoderReading r;
  r.position = static_cast<std::int32_t>(read32(e::addr(e::kPositionLo)));
  r.phase = bus_.read(e::addr(e::kPhase));
  r.magnitude = bus_.read(e::addr(e::kMagnitude));
  r.status = bus_.read(e::addr(e::kStatus));
  return r;
}

std::int32_t Fpga::encoder_position() {
  return static_cast<std::int32_t>(read32(reg::enc::addr(reg::enc::kPositionLo)));
}
std::uint16_t Fpga::encoder_status() { return bus_.read(reg::enc::addr(reg::enc::kStatus)); }
std::int32_t Fpga::encoder_index_position() {
  return static_cast<std::int32_t>(read32(reg::enc::addr(reg::enc::kIndexPositionLo)));
}
void Fpga::encoder_command(std::uint16_t bits) {
  if (bits != 0) bus_.write(reg::enc::addr(reg::enc::kCmd), bits);
}

void Fpga::configure_pwm(const PwmConfig& c) {
  set_pwm_enable(false);
  bus_.write(reg::pwm::addr(reg::pwm::kTop), c.top);
  bus_.write(reg::pwm::addr(reg::pwm::kDeadtime), c.deadtime);
  set_duty(0);
  set_pwm_watchdog(c.watchdog);
  pwm_fault_clear();
}

void Fpga::set_pwm_watchdog(std::uint8_t periods) { bus_.write(reg::pwm::addr(reg::pwm::kWatchdog), periods); }
void Fpga::set_duty(std::int16_t duty) {
  bus_.write(reg::pwm::addr(reg::pwm::kDuty), static_cast<std::uint16_t>(duty));
}
void Fpga::set_pwm_enable(bool on) {
  bus_.write(reg::pwm::addr(reg::pwm::kCtrl), on ? reg::pwm::ctrl::kEnable : std::uint16_t{0});
}
void Fpga::pwm_fault_clear() { bus_.write(reg::pwm::addr(reg::pwm::kCmd), reg::pwm::cmd::kFaultClear); }
std::uint16_t Fpga::pwm_status() { return bus_.read(reg::pwm::addr(reg::pwm::kStatus)); }
std::uint16_t Fpga::pwm_period_count() { return bus_.read(reg::pwm::addr(reg::pwm::kPeriodCount)); }

void Fpga::configure_watchdog(std::uint16_t timeout_ms) {
  kick_watchdog();
  bus_.write(reg::sys::addr(reg::sys::kWdogTimeout), timeout_ms);
  clear_watchdog_expired();
}
void Fpga::kick_watchdog() { bus_.write(reg::sys::addr(reg::sys::kWdogKick), kWatchdogKickValue); }
bool Fpga::watchdog_expired() {
  return (bus_.read(reg::sys::addr(reg::sys::kWdogStatus)) & reg::sys::wdog_status::kExpired) != 0;
}
void Fpga::clear_watchdog_expired() {
  bus_.write(reg::sys::addr(reg::sys::kWdogStatus), reg::sys::wdog_status::kExpired);
}

}  // namespace nf::dsp::hal
