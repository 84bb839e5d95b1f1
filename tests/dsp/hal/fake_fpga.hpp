#pragma once
// A small fake of the FPGA behind the Bus, for the driver's and the firmware's unit tests: the
// register semantics the firmware uses (rc pops of rx_data and frame_data, the low word of a
// 32-bit register latching its high word, w1c irq_status, wo tx.data into a 16-place FIFO drained
// at the line rate, the irq line as status & enable), fed by scripted sensors: FOG frames at
// 1000 /s (the Earth rate the dsp solver's model gives at the true dial, plus bias and noise),
// inclinometer frames at 50 /s, compass sentences at 8 /s, GPS GGA at 1 /s, host lines at given
// times; and a dial driven by the PWM duty through an ideal motor (inertia, viscous friction, held
// still by perfect friction while the gates are off), resting at initial_dial_rad at power-on, with
// the encoder's index mark (latched, like nf_encoder_interp, at each rising edge sampled once per
// PWM period). Faults are injected at given times. Time
// advances only in wait_for_interrupt(), event by event. The register semantics are the generated
// register-file model's (sim/register_file.hpp, from rtl/top/regmap.json), the fake's behaviour
// plugged into it. Not the model FPGA (sim/fpga_model, with the full plant): just enough to make
// the firmware's paths meaningful.

#include <array>
#include <cstdint>
#include <deque>
#include <map>
#include <random>
#include <string>
#include <vector>

#include "dsp/control/position_loop.hpp"
#include "dsp/hal/bus.hpp"
#include "sim/register_file.hpp"

namespace nf::testing {

struct FakeScenario {
  double heading_rad = 0.7;
  double latitude_rad = 0.6824;  // 39.1 N
  double longitude_rad = 2.03;
  double pitch_rad = 0.0698;         // 4 deg
  double roll_rad = -0.0524;         // -3 deg
  double gyro_bias_radps = 2.4e-6;   // 0.5 deg/h
  double gyro_noise_radps = 2.4e-6;  // per frame
  double gyro_scale_factor_ppm = 0;  // the FOG reads (1 + ppm 1e-6) times the true rate
  std::uint64_t seed = 1;
  bool gps = true;
  bool compass = true;
  double compass_error_rad = 0.02;
  std::uint16_t id = 0x4E53;
  bool scratch_ok = true;
  std::int32_t encoder_offset = 123456;  // the count at dial 0
  double initial_dial_rad = 1.7;         // where the dial rests at power-on
  double index_dial_rad = 2.0;           // where the index mark begins (high from there counter-clockwise)
  double index_width_rad = 0.5 * 6.283185307179586 / 2048;  // half a signal period
  bool index_missing = false;                               // no index mark
  double slip_s = -1;                                       // from then, the first PWM period that turns the dial ...
  std::int32_t slip_counts = -65536;                        // ... loses these counts (a signal period)
  std::uint64_t time_origin_us = 0;                         // what the FPGA's time counter reads at the fake's time 0
  // Faults: times in seconds of FPGA time, negative = never.
  double fog_stop_s = -1;
  double fog_bad_status_s = -1;
  int fog_skip_every = 0;  // from fog_skip_s on, every n-th frame is not sent (a counter gap)
  double fog_skip_s = 0;
  // From fog_refuse_s on, every n-th frame is refused by the FPGA's checksum check (counted in
  // cnt_checksum, not delivered). Its counter is not consumed, so only the FPGA's count shows the
  // loss: the firmware's use of the counters is tested on its own.
  int fog_refuse_every = 0;
  double fog_refuse_s = 0;
  double incl_stop_s = -1;
  double tilt_step_s = -1;
  double tilt_step_rad = 0;
  double encoder_fault_s = -1;
  double jam_s = -1;          // the dial sticks from then on
  double overcurrent_s = -1;  // the comparator trips (while the gates are on)
  double watchdog_s = -1;     // the FPGA watchdog expires
};

class FakeFpga final : public dsp::hal::Bus, private sim::regfile::Hardware {
 public:
  explicit FakeFpga(const FakeScenario& scenario = {}, const dsp::PositionLoopSpec& motor = {});

  std::uint16_t read(std::uint16_t addr) override;
  void write(std::uint16_t addr, std::uint16_t value) override;
  bool wait_for_interrupt(std::uint32_t timeout_us) override;

  // Test controls.
  FakeScenario& scenario() { return sc_; }
  double time_s() const { return static_cast<double>(now_us_) * 1e-6; }
  void advance_us(std::uint64_t us);  // advance without stopping at the interrupt
  void host_line_at(double t_s, const std::string& line);
  void push_frame(int port, const std::vector<std::uint8_t>& bytes, std::uint32_t time_us);
  void push_frame_words(int port, const std::vector<std::uint16_t>& words, std::uint32_t time_us);
  void set_checksum_count(int port, std::uint32_t n) { ports_[static_cast<std::size_t>(port)].checksum_count = n; }
  bool wdog_expired() const;
  void push_rx_bytes(int port, const std::string& bytes);
  void set_time_us(std::uint64_t t) { now_us_ = t; }
  // The board's power cycled: the FPGA restarts (the interpolator's count from `encoder_offset` at
  // the dial where it rests, no index latch, registers at reset), the dial stays where it is.
  void power_cycle(std::int32_t encoder_offset);
  bool irq_line() const;

  // What the tests check.
  const std::string& tx_output() const { return tx_out_; }
  // Each sentence sent (complete with CR LF) and the FPGA time its last byte left the UART.
  struct TxLine {
    double t_s;
    std::string text;
  };
  const std::vector<TxLine>& tx_lines() const { return tx_lines_; }
  unsigned long tx_overflows() const { return tx_overflows_; }
  std::size_t tx_fifo_depth() const { return kTxDepth; }
  double dial_rad() const { return dial_; }
  std::int32_t encoder_count() const;
  bool pwm_enabled() const;
  // The stored word of an rw / rws / w1c register at `addr` (what the driver wrote).
  std::uint16_t reg(std::uint16_t addr) const { return regs_.stored(addr); }
  unsigned long wdog_kicks() const { return kicks_; }
  unsigned long pwm_periods_while_irq_enabled() const { return pwm_irq_periods_; }
  unsigned long reads() const { return reads_; }

 private:
  static constexpr std::size_t kTxDepth = 16;
  static constexpr std::uint64_t kPwmPeriodUs = 50;
  static constexpr std::uint64_t kTxByteUs = 87;  // 10 bits at 115200
  struct Port {
    std::deque<std::uint16_t> frame_words;
    std::deque<std::uint32_t> frame_times;
    std::deque<std::uint16_t> rx;
    std::uint32_t frame_time = 0;
    std::uint32_t checksum_count = 0;
  };

  // The fake's blocks behind the register file.
  std::uint32_t value(sim::regfile::Id id, int port) override;
  std::uint16_t pop(sim::regfile::Id id, int port) override;
  void push(sim::regfile::Id id, int port, std::uint16_t v) override;
  void pulse(sim::regfile::Id id, int port, std::uint16_t bits) override;
  void written(sim::regfile::Id id, int port, std::uint32_t old) override;
  std::uint32_t get(sim::regfile::Id id) const { return regs_.get(id); }
  void raise(std::uint16_t bits) { regs_.raise(sim::regfile::Id::kSysIrqStatus, bits); }
  std::uint64_t next_event_us() const;
  std::uint64_t pwm_due() const;
  void run_event(std::uint64_t t);
  void fog_frame();
  void incl_frame();
  void pwm_period();
  double true_pitch() const;

  FakeScenario sc_;
  dsp::PositionLoopSpec motor_;
  sim::regfile::RegisterFile regs_{*this};
  std::array<Port, 6> ports_;
  std::uint64_t now_us_ = 0;
  std::uint64_t next_fog_ = 1000, next_incl_ = 20000, next_compass_ = 125000, next_gps_ = 500000, next_pwm_ = 0;
  std::uint64_t next_tx_ = 0;
  std::deque<std::uint8_t> tx_fifo_;
  std::string tx_out_, tx_partial_;
  std::vector<TxLine> tx_lines_;
  unsigned long tx_overflows_ = 0;
  std::multimap<std::uint64_t, std::string> host_script_;
  std::uint8_t fog_counter_ = 0;
  unsigned long fog_index_ = 0;
  std::mt19937_64 rng_;
  std::normal_distribution<double> normal_{0.0, 1.0};
  double dial_ = 0, rate_ = 0;
  std::int32_t slipped_ = 0, index_position_ = 0;
  bool index_seen_ = false, in_index_ = false;
  void sample_index();
  std::uint16_t pwm_status_ = 0, enc_fault_ = 0;
  bool enc_fault_raised_ = false, wdog_raised_ = false;
  std::uint64_t last_kick_us_ = 0;
  unsigned long kicks_ = 0, pwm_irq_periods_ = 0, reads_ = 0;
};

}  // namespace nf::testing
