#include "sim/host_session.hpp"

#include <cstdlib>

#include <fmt/format.h>

#include "dsp/protocol/nmea.hpp"

namespace nf::sim {
namespace {

std::optional<double> number(std::string_view field) {
  if (field.empty()) return std::nullopt;
  const std::string s(field);
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (end != s.c_str() + s.size()) return std::nullopt;
  return v;
}

}  // namespace

HostSession::HostSession(const HostSessionConfig& config) : cfg_(config) {}

void HostSession::feed(std::string_view bytes, double now_s) {
  for (char c : bytes) {
    if (c == '\n') {
      if (!partial_.empty() && partial_.back() == '\r') partial_.pop_back();
      if (!partial_.empty()) take_line(partial_, now_s);
      partial_.clear();
    } else if (partial_.size() < dsp::protocol::kNmeaMaxLength) {
      // A line that never ends is cut, not kept growing: at the longest sentence split_nmea takes
      // (with its CR), so that a longer one is still refused by its length, not by a cut checksum.
      partial_ += c;
    }
  }
}

void HostSession::take_line(const std::string& line, double now_s) {
  lines_.push_back(line);
  auto s = dsp::protocol::split_nmea(line);
  if (!s) {
    ++bad_lines_;
    return;
  }
  const auto& f = s->fields;
  if (s->address == "PNSKPRG" && !f.empty()) {
    last_state_ = std::string(f[0]);
  } else if (s->address == "PNSKHDG" && f.size() >= 4) {
    HostHeading h;
    h.heading_deg = number(f[0]);
    h.sigma_deg = number(f[1]);
    h.state = std::string(f[2]);
    h.fault_code = static_cast<int>(number(f[3]).value_or(-1));
    h.received_s = now_s;
    last_state_ = h.state;
    last_heading_ = h;
    hdt_.reset();  // the heading sentence sent with this report comes next
  } else if (s->address.size() == 5 && s->address.substr(2) == "HDT" && !f.empty()) {
    HostHdt d;
    d.talker = std::string(s->address.substr(0, 2));
    d.heading_deg = number(f[0]);
    d.sentence = line;
    d.received_s = now_s;
    hdt_ = d;
  }
  // Ready, waiting for a position, or failed before the seek (a BIT or home fault: the seek retries).
  // A fault counts from its heading report, not from the progress sentence sent just before it:
  // else that report, arriving after the SEEK went out, would pass for the SEEK's answer.
  if (last_state_ == "READY" || last_state_ == "WAIT_POSITION" || (s->address == "PNSKHDG" && last_state_ == "FAULT"))
    ready_seen_ = true;
}

std::optional<std::string> HostSession::pending(double now_s) {
  if (script_next_ < cfg_.script.size() && now_s >= cfg_.script[script_next_].at_s)
    return dsp::protocol::finish_nmea(cfg_.script[script_next_++].body);
  if (cfg_.send_talker && !talker_sent_ && now_s >= cfg_.position_at_s) {
    talker_sent_ = true;
    return dsp::protocol::finish_nmea("PNSKCMD,TALKER," + cfg_.heading_talker);
  }
  if (cfg_.send_position && !position_sent_ && now_s >= cfg_.position_at_s) {
    position_sent_ = true;
    const double lat = cfg_.latitude_deg, lon = cfg_.longitude_deg;
    return dsp::protocol::finish_nmea(fmt::format("PNSKCMD,POS,{:.6f},{},{:.6f},{}", std::abs(lat), lat < 0 ? 'S' : 'N',
                                                  std::abs(lon), lon < 0 ? 'W' : 'E'));
  }
  const bool position_first = (cfg_.send_position && !position_sent_) || (cfg_.send_talker && !talker_sent_);
  if (!seek_sent_at_ && !cfg_.seek_command.empty() && !position_first && (ready_seen_ || now_s >= cfg_.seek_latest_s)) {
    seek_sent_at_ = now_s;
    return dsp::protocol::finish_nmea("PNSKCMD," + cfg_.seek_command);
  }
  return std::nullopt;
}

bool HostSession::finished() const {
  return seek_sent_at_ && last_heading_ && last_heading_->received_s > *seek_sent_at_ &&
         (last_heading_->state == "DONE" || last_heading_->state == "FAULT");
}

}  // namespace nf::sim
