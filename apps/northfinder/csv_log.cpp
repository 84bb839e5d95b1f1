#include "apps/northfinder/csv_log.hpp"

#include <charconv>
#include <cmath>
#include <fstream>
#include <optional>
#include <sstream>
#include <string_view>

#include <fmt/format.h>

#include "apps/northfinder/input_error.hpp"
#include "dsp/math/units.hpp"

namespace nf::app {
namespace {

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, 0, "", "cannot open the file");
  std::ostringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) s.remove_suffix(1);
  return s;
}

std::vector<std::string_view> split(std::string_view line) {
  std::vector<std::string_view> cells;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = line.find(',', start);
    cells.push_back(trim(line.substr(start, comma == std::string_view::npos ? std::string_view::npos : comma - start)));
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
  return cells;
}

// Walks the text line by line, skipping blank lines and '#' comments, with 1-based line numbers.
class LineReader {
 public:
  explicit LineReader(const std::string& text) : text_(text) {}
  bool next(std::string_view& line, int& number) {
    while (pos_ < text_.size()) {
      const std::size_t nl = text_.find('\n', pos_);
      const std::size_t end = nl == std::string::npos ? text_.size() : nl;
      std::string_view l = trim(std::string_view(text_).substr(pos_, end - pos_));
      pos_ = end + 1;
      ++line_;
      if (l.empty() || l.front() == '#') continue;
      line = l;
      number = line_;
      return true;
    }
    return false;
  }

 private:
  const std::string& text_;
  std::size_t pos_ = 0;
  int line_ = 0;
};

double parse_number(std::string_view cell, const std::string& file, int line, const std::string& column) {
  double v = 0.0;
  const char* first = cell.data();
  const char* last = cell.data() + cell.size();
  if (!cell.empty() && *first == '+') ++first;
  const auto [ptr, ec] = std::from_chars(first, last, v);
  if (cell.empty() || ec != std::errc() || ptr != last || !std::isfinite(v))
    throw InputError(file, line, column, fmt::format("expected a finite number, got '{}'", cell));
  return v;
}

int parse_position(std::string_view cell, const std::string& file, int line) {
  int v = 0;
  const auto [ptr, ec] = std::from_chars(cell.data(), cell.data() + cell.size(), v);
  if (cell.empty() || ec != std::errc() || ptr != cell.data() + cell.size() || v < 0)
    throw InputError(file, line, "position", fmt::format("expected a position number (0, 1, ...), got '{}'", cell));
  return v;
}

struct Header {
  std::vector<std::string> names;
  int line = 0;
  std::optional<std::size_t> find(std::string_view name) const {
    for (std::size_t i = 0; i < names.size(); ++i)
      if (names[i] == name) return i;
    return std::nullopt;
  }
};

Header read_header(LineReader& reader, const std::string& file) {
  std::string_view line;
  Header h;
  if (!reader.next(line, h.line)) throw InputError(file, 0, "", "empty file (expected a header line of column names)");
  for (std::string_view cell : split(line)) h.names.emplace_back(cell);
  return h;
}

std::size_t require_column(const Header& h, const std::string& file, const char* name) {
  if (auto i = h.find(name)) return *i;
  throw InputError(file, h.line, name,
                   "missing column (the header must name t_s, dial_deg, pitch_deg, roll_deg "
                   "and at least one of gx_dph, gy_dph, gz_dph)");
}

}  // namespace

CsvLog read_csv_log(const std::string& path) { return parse_csv_log(path, slurp(path)); }

CsvLog parse_csv_log(const std::string& file, const std::string& text) {
  LineReader reader(text);
  const Header h = read_header(reader, file);
  const std::size_t c_t = require_column(h, file, "t_s");
  const std::size_t c_dial = require_column(h, file, "dial_deg");
  const std::size_t c_pitch = require_column(h, file, "pitch_deg");
  const std::size_t c_roll = require_column(h, file, "roll_deg");
  std::array<std::optional<std::size_t>, 3> c_rate{h.find("gx_dph"), h.find("gy_dph"), h.find("gz_dph")};
  if (!c_rate[0] && !c_rate[1] && !c_rate[2])
    throw InputError(file, h.line, "gy_dph", "missing column (expected at least one of gx_dph, gy_dph, gz_dph)");

  const std::optional<std::size_t> c_position = h.find("position");

  CsvLog out;
  for (std::size_t i = 0; i < h.names.size(); ++i) {
    const bool used = i == c_t || i == c_dial || i == c_pitch || i == c_roll || c_rate[0] == i || c_rate[1] == i ||
                      c_rate[2] == i || c_position == i;
    if (!used) out.ignored_columns.push_back(h.names[i]);
  }

  dsp::SampleLog& log = out.log;
  std::string_view line;
  int number = 0;
  while (reader.next(line, number)) {
    const std::vector<std::string_view> cells = split(line);
    if (cells.size() != h.names.size())
      throw InputError(file, number, "",
                       fmt::format("expected {} values (as the header), got {}", h.names.size(), cells.size()));
    const double t = parse_number(cells[c_t], file, number, "t_s");
    if (!log.t_s.empty() && !(t > log.t_s.back()))
      throw InputError(file, number, "t_s",
                       fmt::format("time must increase (previous row {}, this row {})", log.t_s.back(), t));
    log.t_s.push_back(t);
    out.lines.push_back(number);
    log.dial_rad.push_back(dsp::deg_to_rad(parse_number(cells[c_dial], file, number, "dial_deg")));
    log.pitch_rad.push_back(dsp::deg_to_rad(parse_number(cells[c_pitch], file, number, "pitch_deg")));
    log.roll_rad.push_back(dsp::deg_to_rad(parse_number(cells[c_roll], file, number, "roll_deg")));
    for (std::size_t a = 0; a < 3; ++a) {
      if (!c_rate[a]) continue;
      log.rate_radps[a].push_back(
          dsp::dph_to_radps(parse_number(cells[*c_rate[a]], file, number, h.names[*c_rate[a]])));
    }
    if (c_position) log.position.push_back(parse_position(cells[*c_position], file, number));
  }
  if (log.size() == 0) throw InputError(file, h.line, "", "no data rows after the header");
  return out;
}

void write_csv_log(std::ostream& out, const dsp::SampleLog& log) {
  out << "t_s,dial_deg,pitch_deg,roll_deg";
  for (dsp::GyroAxis a : dsp::kAllGyroAxes)
    if (log.has(a)) out << ",g" << dsp::axis_name(a) << "_dph";
  const bool numbered = log.position.size() == log.size() && log.size() > 0;
  if (numbered) out << ",position";
  out << '\n';
  std::string row;
  for (std::size_t i = 0; i < log.size(); ++i) {
    row = fmt::format("{:.6f},{:.9f},{:.8f},{:.8f}", log.t_s[i], dsp::rad_to_deg(log.dial_rad[i]),
                      dsp::rad_to_deg(log.pitch_rad[i]), dsp::rad_to_deg(log.roll_rad[i]));
    for (dsp::GyroAxis a : dsp::kAllGyroAxes)
      if (log.has(a)) row += fmt::format(",{:.9g}", dsp::radps_to_dph(log.rate_radps[dsp::axis_index(a)][i]));
    if (numbered) row += fmt::format(",{}", log.position[i]);
    row += '\n';
    out << row;
  }
}

RateColumn read_rate_column(const std::string& path, const std::string& column) {
  const std::string text = slurp(path);
  LineReader reader(text);
  const Header h = read_header(reader, path);
  const std::optional<std::size_t> c_value = h.find(column);
  if (!c_value) throw InputError(path, h.line, column, "missing column (choose one with --column)");
  const std::optional<std::size_t> c_t = h.find("t_s");
  const std::optional<std::size_t> c_dial = h.find("dial_deg");
  RateColumn out;
  std::string_view line;
  int number = 0;
  while (reader.next(line, number)) {
    const std::vector<std::string_view> cells = split(line);
    if (cells.size() != h.names.size())
      throw InputError(path, number, "",
                       fmt::format("expected {} values (as the header), got {}", h.names.size(), cells.size()));
    if (c_t) {
      const double t = parse_number(cells[*c_t], path, number, "t_s");
      if (!out.t_s.empty() && !(t > out.t_s.back())) throw InputError(path, number, "t_s", "time must increase");
      out.t_s.push_back(t);
    }
    out.value.push_back(parse_number(cells[*c_value], path, number, column));
    if (c_dial) out.dial_rad.push_back(dsp::deg_to_rad(parse_number(cells[*c_dial], path, number, "dial_deg")));
  }
  if (out.value.empty()) throw InputError(path, h.line, "", "no data rows after the header");
  return out;
}

}  // namespace nf::app
