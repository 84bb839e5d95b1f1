#pragma once
// The firmware: the FPGA driver, the sensor decoders, the position loop and the workflow, joined.
// Every platform runs it the same way:
//
//   nf::dsp::app::Firmware fw(bus, config);
//   for (;;) { fw.poll(); bus.wait_for_interrupt(fw.next_timeout_us()); }
//
// The constructor tests the bus (sys.id, sys.scratch) and programs the FPGA: the ports (FOG and
// inclinometer in frame mode from their profiles, compass, GPS and host in byte mode, the output
// UART), the encoder interface, the PWM (gates off), the FPGA watchdog and the interrupts. Each
// poll():
//   1. reads the FPGA time and irq_status, acknowledges what it read (before draining, so an
//      event arriving meanwhile raises the line again);
//   2. on the PWM-period interrupt (enabled only while the workflow turns the dial) runs one
//      PositionLoop::update() on the encoder count and the PWM flags and writes the duty;
//      then reads the interpolator's index latch (before the host's lines: a SEEK's fault clear
//      also clears index_seen): in HOMING it runs dsp/control's Homing on the loop, then counts the
//      dial from the mark plus the calibration's index offset; once homed it checks every later
//      crossing against the mark's edges (every poll while the loop runs, every sweep else): one
//      off by more than its scatter is fault encoder_slip;
//   3. drains the ports whose interrupt is pending (all of them every sweep_period): FOG frames
//      (decoded, counter gaps counted, the encoder read with each) and inclinometer frames to the
//      workflow, compass, GPS and host lines to their decoders;
//   4. every second takes the FOG port's counters' differences (frames refused by the checksum,
//      lost to full buffers) to the workflow's frame-loss count;
//   5. ticks the workflow, moves its sentences to the output UART (queued in the driver while
//      its FIFO is full, the tx_empty interrupt enabled while some wait), kicks the watchdog.

#include <cstdint>
#include <optional>

#include "dsp/app/config.hpp"
#include "dsp/app/faults.hpp"
#include "dsp/app/line_buffer.hpp"
#include "dsp/app/state.hpp"
#include "dsp/app/workflow.hpp"
#include "dsp/control/encoder_angle.hpp"
#include "dsp/control/homing.hpp"
#include "dsp/control/position_loop.hpp"
#include "dsp/hal/bus.hpp"
#include "dsp/hal/fpga.hpp"
#include "dsp/protocol/fog_frame.hpp"
#include "dsp/protocol/host_command.hpp"
#include "dsp/protocol/nmea.hpp"

namespace nf::dsp::app {

struct FirmwareCounters {
  unsigned long polls = 0;
  unsigned long loop_updates = 0;
  unsigned long fog_frames = 0, fog_lost = 0, fog_decode_errors = 0;
  unsigned long fog_refused = 0;  // FPGA counters: checksum refusals, assembler and FIFO overruns
  unsigned long incl_frames = 0, incl_decode_errors = 0;
  unsigned long compass_lines = 0, gps_lines = 0, host_lines = 0, bad_lines = 0;
  unsigned long index_crossings = 0;  // crossings of the index mark checked once homed
  unsigned long long_lines = 0;       // ASCII lines longer than their port's buffer, dropped whole (not in *_lines)
};

class Firmware {
 public:
  Firmware(hal::Bus& bus, const FirmwareConfig& config);

  void poll();
  // How long the platform may sleep before the next poll if no interrupt comes (microseconds,
  // at least 1, at most config.limits.max_sleep_s).
  std::uint32_t next_timeout_us() const;

  State state() const { return workflow_.state(); }
  FaultCode fault() const { return workflow_.fault(); }
  const Result* result() const { return workflow_.result(); }

  const Workflow& workflow() const { return workflow_; }
  const FirmwareCounters& counters() const { return counters_; }
  const std::optional<PositionLoop>& loop() const { return loop_; }
  // The index mark's edges once homed (none before, or after counts were lost).
  const std::optional<IndexEdges>& index_edges() const { return edges_; }
  const InstallationCalibration& calibration() const { return cfg_.calibration; }
  hal::Fpga& fpga() { return fpga_; }
  double time_s() const { return static_cast<double>(now_us_) * 1e-6; }

 private:
  void update_time();
  double frame_time_s(std::uint32_t frame_us) const;
  void attach_loop();
  IndexLatch read_index_latch();
  void watch_index(double now);
  void set_reference(const IndexEdges& edges);
  void take_calibration(const protocol::HostCommand& c);
  void run_loop();
  void engage(bool on);
  void drain_fog();
  void drain_inclinometer();
  template <class OnLine>
  void drain_lines(hal::Port port, LineBuffer& buffer, OnLine on_line);
  void take_counters();
  void clear_fpga_faults();
  void send_output();

  FirmwareConfig cfg_;
  hal::Fpga fpga_;
  Workflow workflow_;
  std::optional<PositionLoop> loop_;
  EncoderAngle angle_;
  std::optional<Homing> homing_;
  std::optional<IndexEdges> edges_;
  IndexLatch last_latch_;
  double next_index_s_ = 0;
  bool bus_ok_ = false;
  bool engaged_ = false;
  bool pwm_enable_ = false;

  std::uint64_t now_us_ = 0;  // FPGA time unwrapped
  std::uint32_t last_us_ = 0;
  double start_s_ = 0;  // FPGA time of the constructor
  double next_sweep_s_ = 0;
  double next_counters_s_ = 0;
  std::optional<hal::PortCounters> last_counters_;

  protocol::FogCounterTracker fog_counter_;
  LineBuffer compass_;  // 19-character lines: the default capacity
  // The NMEA ports hold the longest sentence the decoders take (protocol::kNmeaMaxLength).
  LineBuffer gps_{line_capacity_for(protocol::kNmeaMaxLength)}, host_{line_capacity_for(protocol::kNmeaMaxLength)};
  FirmwareCounters counters_;
};

}  // namespace nf::dsp::app
