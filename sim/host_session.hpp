#pragma once
// The host (display or PC) on the instrument's output port, as a scenario drives it at either
// fidelity: it listens to the sentences the firmware sends, asks for its heading talker when it
// wants another than the firmware's default ($PNSKCMD,TALKER), gives the site position when the
// instrument has no GPS ($PNSKCMD,POS), asks for a seek once the firmware reports it is ready or
// waiting for a position ($PNSKCMD,SEEK), and keeps the last heading report and the heading
// sentence ($xxHDT) that followed it. The platform moves bytes: feed() what the output UART sent,
// send what pending() returns on the host's line. A run ends once finished() and the output is
// drained (nothing left in the firmware's queue or the FPGA's FIFO, !mid_line()): the $HEHDT sent
// after the final $PNSKHDG is then in.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "dsp/protocol/output_sentence.hpp"

namespace nf::sim {

// A line the host sends at a given time whatever it has heard (body without $ and checksum).
struct TimedLine {
  double at_s = 0.0;
  std::string body;
};

struct HostSessionConfig {
  std::string seek_command = "SEEK,2POS";  // after $PNSKCMD, (mode and dwell: host_command.hpp); empty: none
  std::string heading_talker{dsp::protocol::kDefaultHeadingTalker};  // the talker it reads the HDT from
  bool send_talker = false;    // TALKER,<heading_talker> once, at position_at_s, first
  bool send_position = false;  // POS once, at position_at_s
  double latitude_deg = 0.0, longitude_deg = 0.0;
  double position_at_s = 0.5;
  // The SEEK goes when a progress or heading sentence reports READY, WAIT_POSITION or FAULT (a
  // failed BIT or home: the seek retries it), or at this time at the latest (a firmware that never
  // reports its state still gets asked).
  double seek_latest_s = 20.0;
  std::vector<TimedLine> script;  // besides, these lines at their times, in order (a test's commands)
};

// The last $PNSKHDG the host received.
struct HostHeading {
  std::optional<double> heading_deg;
  std::optional<double> sigma_deg;
  std::string state;
  int fault_code = 0;
  double received_s = 0.0;
};

// The heading sentence ($<talker>HDT,<heading>,T) that followed the last $PNSKHDG.
struct HostHdt {
  std::string talker;                 // "HE", "HC", ...
  std::optional<double> heading_deg;  // absent: the field was empty (no valid heading)
  std::string sentence;               // as received
  double received_s = 0.0;
};

class HostSession {
 public:
  explicit HostSession(const HostSessionConfig& config);

  // Bytes the output UART sent, as they arrive (lines may be split across calls).
  void feed(std::string_view bytes, double now_s);
  // What the host sends now (a whole sentence with CR LF), if anything.
  std::optional<std::string> pending(double now_s);

  bool seek_sent() const { return seek_sent_at_.has_value(); }
  // The firmware's answer to the seek: a heading report in DONE or FAULT after the seek.
  bool finished() const;
  const std::optional<HostHeading>& last_heading() const { return last_heading_; }
  // The $xxHDT received after the last $PNSKHDG (none yet: nullopt).
  const std::optional<HostHdt>& hdt_after_heading() const { return hdt_; }
  // Part of a line received (the rest still on its way).
  bool mid_line() const { return !partial_.empty(); }
  const std::string& last_state() const { return last_state_; }
  const std::vector<std::string>& lines() const { return lines_; }  // every sentence, as received
  int bad_lines() const { return bad_lines_; }                      // refused by their checksum

 private:
  void take_line(const std::string& line, double now_s);

  HostSessionConfig cfg_;
  std::string partial_;
  std::vector<std::string> lines_;
  std::string last_state_;
  std::optional<HostHeading> last_heading_;
  std::optional<HostHdt> hdt_;
  std::optional<double> seek_sent_at_;
  bool talker_sent_ = false;
  std::size_t script_next_ = 0;
  bool position_sent_ = false;
  bool ready_seen_ = false;
  int bad_lines_ = 0;
};

}  // namespace nf::sim
