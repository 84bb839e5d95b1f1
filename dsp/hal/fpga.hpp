#pragma once
// The FPGA driver: every register access the firmware makes goes through this class, over a Bus
// (dsp/hal/bus.hpp), with the addresses and fields of the generated register map
// (rtl/top/regmap.json, docs/registers.md). It knows the registers' side effects (a frame_data or
// rx_data read pops, a 32-bit register is read low word first, which latches the high word,
// irq_status is write-1-to-clear) and keeps what the firmware must not lose between calls: the
// transmit queue (sentences wait here until the output UART's FIFO has room, never overflowing
// it) and the cached interrupt enables.
//
// Frames with a bad checksum never reach the DSP: the FPGA's frame assembler drops and counts
// them (counters()); the firmware takes differences of the counters to count losses.

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "dsp/hal/bus.hpp"
#include "dsp/hal/registers.hpp"
#include "refmodel/serial/frame_profile.hpp"

namespace nf::dsp::hal {

using Port = reg::uart::Port;

inline constexpr double kFpgaClockHz = 100e6;
inline constexpr std::uint16_t kWatchdogKickValue = 0xA5C3;  // sys.wdog_kick: other values are ignored

// One receive port's line and mode. `profile` set: frame mode, the frame assembler programmed from
// the profile (header, length, checksum: one source of truth with the decoders); nullptr: byte mode.
struct PortConfig {
  std::uint32_t baud = 115200;
  std::uint8_t parity = 0;  // 0 none, 1 even, 2 odd
  bool stop2 = false;
  const ref::FrameProfile* profile = nullptr;
};

// A whole frame popped from a port's frame FIFO, checksum already verified by the FPGA.
struct Frame {
  std::array<std::uint8_t, ref::kMaxFrameLen> bytes{};
  std::size_t size = 0;
  std::uint32_t time_us = 0;  // start-bit time of the first header byte (FPGA microseconds)
};

// One byte popped in byte mode.
struct RxByte {
  std::uint8_t data = 0;
  std::uint8_t flags = 0;  // {noise, break, parity error, framing error}, bit 3..0
  bool gap = false;        // bytes were dropped just before this one
};

// A port's counters (32-bit ones wrap: take differences).
struct PortCounters {
  std::uint32_t good = 0;              // frames with a good checksum
  std::uint32_t checksum = 0;          // frames refused by their checksum
  std::uint32_t skipped = 0;           // bytes skipped while hunting for a header
  std::uint32_t overrun = 0;           // frames lost to a full assembler buffer
  std::uint32_t line_err = 0;          // bytes with a line error
  std::uint16_t overrun_count = 0;     // bytes dropped on a full receive FIFO (16 bits, wraps)
  std::uint16_t frame_drop_count = 0;  // frames dropped on a full frame FIFO (16 bits, wraps)
};

struct EncoderConfig {
  std::uint16_t adc_period = 5000;  // clocks between conversions (20 kS/s at 100 MHz)
  std::uint16_t amp_min = 12000;    // amplitude window (input LSB); outside it the amplitude fault
  std::uint16_t amp_max = 36000;
  std::int16_t sin_offset = 0, cos_offset = 0;
  std::uint16_t sin_gain = 0x4000, cos_gain = 0x4000;  // Q2.14
  std::int16_t quad = 0;                               // Q1.15
};

struct EncoderReading {
  std::int32_t position = 0;  // 2^16 per signal period
  std::uint16_t phase = 0;
  std::uint16_t magnitude = 0;
  std::uint16_t status = 0;  // reg::enc::status bits
  bool fault() const { return (status & (reg::enc::status::kFaultAmplitude | reg::enc::status::kFaultOverspeed)) != 0; }
};

struct PwmConfig {
  std::uint16_t top = 2500;    // f_pwm = f_clk / (2 top)
  std::uint8_t deadtime = 50;  // clocks
  std::uint8_t watchdog = 4;   // periods without a duty write before the gates go off (0 off)
};

class Fpga {
 public:
  explicit Fpga(Bus& bus, double clock_hz = kFpgaClockHz);

  Bus& bus() { return bus_; }

  // Identification and the bus test of the built-in test.
  std::uint16_t id();
  std::uint16_t version();
  // Writes two complementary patterns to sys.scratch and reads each back.
  bool scratch_test();

  // Time: the free-running microsecond counter (wraps after 71.6 minutes).
  std::uint32_t time_us();

  // Interrupts. enable() sets the whole mask; set_enabled() turns some bits on or off.
  std::uint16_t irq_status();
  void irq_ack(std::uint16_t bits);
  void irq_enable(std::uint16_t mask);
  void irq_set_enabled(std::uint16_t bits, bool on);
  std::uint16_t irq_enabled() const { return irq_enable_; }

  // Serial receive ports.
  void configure_port(Port port, const PortConfig& config);
  // The instrument's ports: FOG 921600 frame mode (kFogProfile), inclinometer 115200 frame mode
  // (kInclinometerProfile), compass 19200, GPS 9600, spare and host 115200 in byte mode; the output
  // UART 115200 8N1.
  void configure_instrument_ports();
  // A whole frame, or nothing when the frame FIFO is empty. Words that do not make a frame (a
  // missing first or last mark, an overlong one) are discarded and counted in malformed_frames().
  std::optional<Frame> pop_frame(Port port);
  std::optional<RxByte> pop_byte(Port port);
  // Pops up to `max` bytes (data only; bytes with line-error flags are dropped and counted in
  // line_error_bytes()); returns how many were stored.
  std::size_t pop_bytes(Port port, std::uint8_t* out, std::size_t max);
  PortCounters counters(Port port);
  std::uint16_t port_status(Port port);
  void clear_port_sticky(Port port);
  unsigned long malformed_frames() const { return malformed_frames_; }
  unsigned long line_error_bytes() const { return line_error_bytes_; }

  // Output UART.
  void configure_tx(std::uint32_t baud);
  // Queues `text` and sends what fits now; the rest goes out in later flush_tx() calls as the FIFO
  // frees room. Text beyond the queue's capacity is dropped whole and counted.
  void write_tx(std::string_view text);
  // Sends as much of the queue as the FIFO has room for (status.free); returns the bytes written.
  std::size_t flush_tx();
  std::size_t tx_pending() const { return tx_queue_.size() - tx_head_; }
  unsigned long tx_dropped() const { return tx_dropped_; }
  static constexpr std::size_t kTxQueueCapacity = 4096;

  // Encoder interface and interpolator.
  void configure_encoder(const EncoderConfig& config);
  // position (low word first: it captures the high word, phase and magnitude), phase, magnitude, status.
  EncoderReading read_encoder();
  // Position only (two reads).
  std::int32_t encoder_position();
  std::uint16_t encoder_status();
  std::int32_t encoder_index_position();
  void encoder_command(std::uint16_t bits);  // reg::enc::cmd bits

  // PWM.
  void configure_pwm(const PwmConfig& config);
  void set_pwm_watchdog(std::uint8_t periods);
  void set_duty(std::int16_t duty);
  void set_pwm_enable(bool on);
  void pwm_fault_clear();
  std::uint16_t pwm_status();
  std::uint16_t pwm_period_count();

  // FPGA watchdog.
  void configure_watchdog(std::uint16_t timeout_ms);
  void kick_watchdog();
  bool watchdog_expired();
  void clear_watchdog_expired();

 private:
  std::uint32_t read32(std::uint16_t lo_addr);  // low word first
  void write32(std::uint16_t lo_addr, std::uint32_t value);

  Bus& bus_;
  double clock_hz_;
  std::uint16_t irq_enable_ = 0;
  std::string tx_queue_;
  std::size_t tx_head_ = 0;
  unsigned long tx_dropped_ = 0;
  unsigned long malformed_frames_ = 0;
  unsigned long line_error_bytes_ = 0;
};

}  // namespace nf::dsp::hal
