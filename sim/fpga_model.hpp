#pragma once
// The transaction-level model of the FPGA top (rtl/top, register map rtl/top/regmap.json) behind
// the firmware's Bus: every register with its access semantics, the microsecond timestamp, six
// serial receive ports delivering bytes or whole checked frames, the output UART, the encoder
// interpolator on the plant's sin/cos signals, nf_pwm at period level on the plant's bridge, the
// watchdogs and the interrupt line. Frames and samples are values, not bit streams: minutes of
// instrument time run in well under a second. docs/simulation.md, "FPGA model", lists what is
// exact and what is simplified.
//
// Time is FPGA clocks (clock_hz, 100 MHz). Bus accesses take no time; time advances only in
// wait_for_interrupt(), event by event (a transmission starts, a byte or frame becomes readable,
// a PWM period starts, an ADC conversion, a transmitted byte ends, a watchdog expires, a fault
// injection) to the first event that raises the interrupt line, or the timeout.
//
//   Serial receive ports (uart.* instances fog, incl, compass, gps, spare, host): the plant's
//     sensors and host_send() put bytes on the lines (8N1, back to back). A byte becomes readable
//     at the middle of its stop bit, stamped with its start bit's time (us). The receiver must be
//     configured: baud 0 receives nothing; a baud more than 3 % off the sender's, or parity set,
//     flags every byte with a framing (parity) error. Frame mode (ctrl.frame_en): the bytes of a
//     transmission go at its last byte's time to a frame assembler with nf_frame_asm's rules
//     (header hunt, checksum, re-scan from the next byte after a bad one, line errors and gaps
//     break a frame; counters cnt_*); good frames enter the frame FIFO whole or are dropped whole.
//     Byte mode: the 16-byte receive FIFO, overrun and gap bits.
//   Output UART: the transmit FIFO drains at the programmed line rate (start, 8 data, parity,
//     stop bits) into host_received().
//   Encoder: ADC conversions every adc_period clocks (while enc.ctrl.adc_en) through the refmodel
//     interpolator's correction, CORDIC and tracker (nf::ref::encoder). Every conversion is taken
//     while the PWM is stepped (below); otherwise the dial is at rest and conversions are taken
//     lazily: at a read of an enc register and at each fault-injection time, the latest
//     conversion instant is sampled once and the sample count advanced by the conversions
//     skipped.
//   PWM: nf_pwm at period level (nf::ref::pwm::PwmPeriod's exact gate pattern per period, the
//     plant integrated over it: sim/pwm_bridge.hpp); the duty written during a period is taken at
//     the next period start; the gates are off for a period that starts with enable low, a latched
//     over-current, the PWM watchdog tripped or the FPGA watchdog expired; enable falling or the
//     FPGA watchdog expiring inside a period integrates that period again with the gates off from
//     that clock (a rising enable acts from the next period start: at most one period late).
//     Periods are stepped while ctrl.enable, or irq_enable.pwm_period, or the dial still moves or
//     carries current; otherwise the period counter and grid advance arithmetically.
//   Watchdog (sys.wdog_*, as rtl/top's nf_watchdog): expires wdog_timeout ms after the last kick
//     (0xA5C3) and stays expired until the next kick; wdog_status.expired is set while it is, and
//     the PWM gates are off while that bit is set.
//   Interrupts (as rtl/top's nf_irq): irq_status bits set on events (a kept frame; a byte into an
//     empty receive FIFO; a period start; the rising edge of any fault; the tx FIFO running
//     empty), cleared by writing 1; the line is status & enable.

#include <array>
#include <cstdint>
#include <deque>
#include <memory>
#include <string>

#include "dsp/hal/bus.hpp"
#include "refmodel/serial/generated/serial_consts.hpp"
#include "refmodel/top/generated/top_consts.hpp"
#include "sim/plant.hpp"

namespace nf::sim {

struct FpgaModelConfig {
  double clock_hz = 100e6;
  // The FIFOs of rtl/top (refmodel/top/top_consts.json, refmodel/serial/serial_consts.json).
  std::size_t frame_fifo_words = ref::top::Consts::kFrameFifoWords;           // per port: nf_frame_fifo Depth
  std::size_t frame_fifo_frames = ref::top::Consts::kFrameFifoFrames;         // frames whose time it holds
  std::size_t rx_fifo_bytes = 1u << ref::serial::Consts::kPortFifoDepthLog2;  // nf_serial_port's byte FIFO
  std::size_t tx_fifo_bytes = ref::top::Consts::kTxFifoBytes;                 // the output UART's FIFO
  int bridge_substeps = 10;                                                   // plant integration steps per PWM period
  double host_baud = 115200.0;                                                // the host's sender (host_send)
};

struct FpgaModelStats {
  std::uint64_t events = 0, pwm_periods = 0, adc_samples = 0, frames = 0, reads = 0, writes = 0, waits = 0;
};

class FpgaModel : public dsp::hal::Bus {
 public:
  explicit FpgaModel(Plant& plant, const FpgaModelConfig& config = {});
  ~FpgaModel() override;

  std::uint16_t read(std::uint16_t addr) override;
  void write(std::uint16_t addr, std::uint16_t value) override;
  bool wait_for_interrupt(std::uint32_t timeout_us) override;

  // The host: sends text on the host port's line (after what is queued), and what the output
  // UART has sent so far.
  void host_send(const std::string& text);
  const std::string& host_received() const;
  std::string take_host_received();
  // The output UART has nothing left to send: its FIFO empty, no byte on the line.
  bool tx_idle() const;

  bool irq_line() const;
  std::uint64_t clock() const;
  double time_s() const;
  Plant& plant();
  const FpgaModelStats& stats() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace nf::sim
