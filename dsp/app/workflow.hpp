#pragma once
// The workflow state machine (DESIGN.md "Workflow", paper section 2.2), without I/O: the firmware
// (firmware.hpp) decodes what the FPGA delivers into the events below, with FPGA timestamps in
// seconds, and moves the output sentences and the turntable commands to the hardware.
//
//   POWER_ON -> HOMING: the dial to the encoder's index mark (the firmware runs dsp/control's
//                    Homing on the loop and reports on_homed(); the dial is counted from the mark
//                    and the calibration's index offset from then on). Again after a fault that
//                    may have cost encoder counts (index_missing, encoder_slip, encoder_signal).
//            -> BIT: bus (the firmware's id/scratch test), FOG frames arrive with status ok, the
//                    inclinometer is alive, the encoder reports no amplitude fault, the motor
//                    turns the dial out by bit_turn_rad and back.
//            -> WAIT_POSITION until a GPS fix or the host's POS gives the latitude -> READY.
//   SEEK:    2POS: COARSE (compass mean, the +-10 deg rule of plan_dial_angles), then
//            TURNING -> DWELL at each planned dial -> INDEX_CHECK -> SOLVING -> DONE; 4POS / NPOS
//            skip the coarse step (and solve without a latitude when none is known: the solver
//            estimates it). Homed, the planned dials are taken to the turn clockwise of the index
//            mark (the dial never ends a run counter-clockwise of it, so the next home finds the
//            same mark and the cable never winds up) and visited clockwise from the mark;
//            INDEX_CHECK turns counter-clockwise through the mark and back clockwise to rest beside
//            it (the firmware checks each crossing: a count lost in any turn is encoder_slip before
//            a heading is given; no crossing seen is index_missing; the next home starts there).
//   Any failure -> FAULT with its FaultCode; a new SEEK starts again (the fault cleared), ABORT
//   releases the turntable and returns to READY (or WAIT_POSITION).
//
// Dwell: the first limits.settle_s after the loop settled are discarded; then every FOG frame (its
// FPGA time, its rate, the dial from the encoder read with it, the inclinometer's last tilt)
// goes into a SampleLog of this dwell (averaged in blocks when the dwell is long), reduced at its
// end by summarize_dwell (dsp/northfinding: robust mean and sigma). The solver gets one
// PositionMeasurement per dial. The turntable is commanded through the PositionLoop; the firmware
// runs it on the PWM-period interrupt only while loop_wanted() (turns), so a dwell costs only the
// sensor frames.
//
// Output (take_output()): $PNSKPRG at each state change and every report_period_s; $PNSKHDG +
// $HEHDT (the talker config.heading_talker, or the host's TALKER) at DONE (heading and 1-sigma),
// FAULT (no heading, the code), ABORT, STATUS and TALKER; $PNSKNAK for a refused host command.

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "dsp/app/config.hpp"
#include "dsp/app/faults.hpp"
#include "dsp/app/state.hpp"
#include "dsp/common/expected.hpp"
#include "dsp/control/position_loop.hpp"
#include "dsp/northfinding/general_solver.hpp"
#include "dsp/northfinding/measurement.hpp"
#include "dsp/northfinding/sample_log.hpp"
#include "dsp/protocol/host_command.hpp"

namespace nf::dsp::app {

// One FOG frame as the workflow sees it.
struct GyroSample {
  double t_s = 0;            // FPGA time of the frame's first byte
  double rate_radps = 0;     // about config.fog_axis
  bool healthy = true;       // FogFrame::healthy()
  unsigned lost_before = 0;  // frames missing before this one (the counter)
  double dial_rad = 0;       // encoder, unwrapped, read with the frame
  bool encoder_fault = false;
};

struct TiltSample {
  double t_s = 0;
  double pitch_rad = 0, roll_rad = 0;
};

struct Result {
  double heading_rad = 0;
  double sigma_rad = 0;
  std::optional<double> coarse_heading_rad;
  Solution solution;
  std::vector<PositionMeasurement> positions;
  double finished_s = 0;
};

class Workflow {
 public:
  explicit Workflow(const FirmwareConfig& config);

  // The turntable's loop, once the firmware has the encoder's reference count (before, the BIT's
  // motor check waits).
  void attach_loop(PositionLoop* loop) { loop_ = loop; }

  // Power-on: the bus test's verdict; HOMING (or BIT without the home) starts, or FAULT bus.
  void start(double t_s, bool bus_ok);
  // The firmware found the index mark: the BIT starts.
  void on_homed(double t_s);
  // The firmware checked a crossing of the index mark against its edges, and it passed.
  void on_index_crossing() { ++index_crossings_; }
  // The calibration the firmware now applies (a $PNSKCAL): reported in a $PNSKPRG at once; a DONE
  // heading made with the old one is dropped (READY again).
  void set_calibration(double t_s, const InstallationCalibration& c);
  const InstallationCalibration& calibration() const { return cfg_.calibration; }

  void on_gyro(const GyroSample& s);
  void on_tilt(const TiltSample& s);
  void on_compass(double t_s, double heading_rad);
  void on_position(double t_s, double latitude_rad, double longitude_rad);
  void on_command(double t_s, const protocol::HostCommand& c);
  // A host line the command parser refused: $PNSKNAK with its field and reason, nothing else.
  void refuse_command(const Error& why);
  // FOG frames the FPGA refused (checksum) or dropped (full FIFO) since the last call.
  void on_frames_refused(unsigned long n) { refused_ += n; }
  // A fault found by the firmware itself (FPGA watchdog expired, ...).
  void fail(double t_s, FaultCode f);
  // Time passes: timeouts, the loop's progress, progress reports.
  void tick(double t_s);

  State state() const { return state_; }
  FaultCode fault() const { return fault_; }
  const Result* result() const { return result_ ? &*result_ : nullptr; }
  // The position loop must run on the PWM-period interrupt (a turn is in progress).
  bool loop_wanted() const { return loop_wanted_; }
  // The firmware must home the dial now.
  bool homing_wanted() const { return state_ == State::kHoming; }
  // Turning, seeking or testing: the calibration must not change under the dial's frame now.
  bool busy() const;
  // The next time tick() has something to do (a timeout, a report), seconds.
  double next_deadline_s() const;
  // Sentences for the output port, in order (moved out).
  std::vector<std::string> take_output();

  // Diagnostics.
  int position_index() const { return static_cast<int>(run_.index); }
  int positions() const { return static_cast<int>(run_.dials.size()); }
  std::optional<double> latitude_rad() const { return latitude_; }
  unsigned long gyro_frames() const { return gyro_frames_; }

 private:
  enum class BitStep : std::uint8_t { kSensors, kMotorOut, kMotorBack };

  struct Block {  // frames averaged into one log sample
    int n = 0;
    double t = 0, rate = 0, dial = 0, pitch = 0, roll = 0;
  };
  struct Run {
    protocol::SeekMode mode = protocol::SeekMode::TwoPosition;
    int positions = 2;
    double dwell_s = 60;
    bool started = false;  // planned and turning (false while waiting for a position)
    double seek_s = 0;     // when the SEEK came
    std::optional<double> coarse_rad;
    double compass_s = 0, compass_c = 0;
    int compass_n = 0;
    std::vector<double> dials;
    std::size_t index = 0;
    std::vector<PositionMeasurement> measured;
    // The current dwell.
    bool recording = false;
    double record_start_s = 0;
    SampleLog log;
    Block block;
    int block_frames = 1;
    double rate_block_sum = 0;
    int rate_block_n = 0;
    std::optional<double> rate_ref;
    std::optional<TiltSample> tilt_ref;
    std::optional<double> dial_ref;
    unsigned long frames = 0, lost = 0;
  };

  void enter(double t_s, State s);
  void report_progress(double t_s);
  void report_heading();
  void begin_seek(double t_s);
  void continue_seek(double t_s);
  void start_bit(double t_s);
  void start_home(double t_s);
  void plan(double t_s);
  void start_turn(double t_s);
  void start_dwell(double t_s);
  void finish_dwell(double t_s);
  void start_index_check(double t_s);
  void tick_index_check(double t_s);
  void solve(double t_s);
  double calibration_sigma(const std::vector<PositionMeasurement>& positions, const SolverOptions& o,
                           const Solution& s) const;
  void release_turntable();
  void tick_bit(double t_s);
  void tick_turn(double t_s);
  bool seeking() const;
  double seconds_left(double t_s) const;
  void record(const GyroSample& s);
  void push_block();
  unsigned long lost_in_dwell() const;

  FirmwareConfig cfg_;
  PositionLoop* loop_ = nullptr;
  State state_ = State::kPowerOn;
  FaultCode fault_ = FaultCode::kNone;
  std::optional<Result> result_;
  bool loop_wanted_ = false;
  std::vector<std::string> out_;
  double now_s_ = 0;
  double state_s_ = 0;  // when the current state was entered
  double next_report_s_ = 0;

  // Sensors.
  double last_gyro_s_ = -1, last_tilt_s_ = -1;
  unsigned long gyro_frames_ = 0;
  unsigned long refused_ = 0;  // accumulated since the dwell's start
  std::optional<TiltSample> tilt_;
  // The compass's recent readings (unit vectors), for the solver's tie-break outside the
  // two-position mode's coarse step.
  static constexpr int kRecentCompass = 8;
  std::array<double, kRecentCompass> compass_sin_{}, compass_cos_{};
  int compass_count_ = 0;
  double last_compass_s_ = -1;
  std::optional<double> recent_compass_heading(double t_s) const;
  std::optional<double> latitude_, longitude_;

  // BIT.
  BitStep bit_step_ = BitStep::kSensors;
  int bit_gyro_ok_ = 0, bit_gyro_bad_ = 0, bit_tilt_ = 0;
  bool bit_passed_ = false;
  bool homed_ = false;  // the dial's reference is the index mark (home_to_index)
  unsigned long index_crossings_ = 0;
  // INDEX_CHECK: the moves left, the crossings counted when it began.
  std::vector<double> check_moves_;
  unsigned long check_crossings_ = 0;
  double bit_dial0_ = 0;
  double last_dial_rad_ = 0;
  double turn_start_s_ = 0;
  std::uint64_t turn_updates_ = 0;  // the loop's update count when the turn was commanded

  // Seek.
  std::optional<protocol::HostCommand> pending_seek_;
  bool seek_waiting_ = false;  // a SEEK waits for a position (WAIT_POSITION)
  Run run_;
};

}  // namespace nf::dsp::app
