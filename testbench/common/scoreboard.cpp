#include "testbench/common/scoreboard.hpp"

#include <algorithm>
#include <ostream>
#include <sstream>
#include <utility>

namespace nf::tb {

Scoreboard::Scoreboard(std::string block, std::uint64_t inject_mismatch)
    : block_(std::move(block)), inject_(inject_mismatch) {}

bool Scoreboard::check(std::uint64_t cycle, std::uint64_t index, const std::function<std::string()>& inputs,
                       std::initializer_list<Field> fields) {
  ++checks_;
  const bool corrupt = inject_ != 0 && checks_ == inject_;
  bool match = true;
  for (const Field& f : fields) {
    const std::int64_t predicted = (corrupt && &f == fields.begin()) ? f.predicted ^ 1 : f.predicted;
    if (f.actual != predicted) match = false;
  }
  if (match) return true;
  if (mismatches_++ == 0) {
    first_check_ = checks_;
    std::ostringstream os;
    os << "first at check " << checks_ << " (cycle " << cycle << ", sample index " << index << ")\n"
       << "  inputs: " << inputs() << "\n"
       << "  field                      actual      predicted\n";
    for (const Field& f : fields) {
      const std::int64_t predicted = (corrupt && &f == fields.begin()) ? f.predicted ^ 1 : f.predicted;
      os << "  " << (f.actual != predicted ? "* " : "  ") << f.name;
      for (std::size_t n = std::char_traits<char>::length(f.name); n < 22; ++n) os << ' ';
      os << ' ' << f.actual << "  " << predicted << "\n";
    }
    if (corrupt) os << "  (prediction corrupted on purpose: --inject-mismatch " << inject_ << ")\n";
    first_report_ = os.str();
  }
  return false;
}

void Scoreboard::declare(const std::string& point) {
  if (std::none_of(coverage_.begin(), coverage_.end(), [&](const auto& c) { return c.first == point; })) {
    coverage_.emplace_back(point, 0);
  }
}

void Scoreboard::cover(const std::string& point, bool hit) {
  if (!hit) return;
  for (auto& c : coverage_) {
    if (c.first == point) {
      ++c.second;
      return;
    }
  }
  coverage_.emplace_back(point, 1);
}

int Scoreboard::verdict(std::ostream& os) const {
  std::vector<std::string> holes;
  for (const auto& c : coverage_) {
    if (c.second == 0) holes.push_back(c.first);
  }
  const bool pass = checks_ > 0 && mismatches_ == 0 && holes.empty();
  os << block_ << ": " << checks_ << " checks, coverage:";
  for (const auto& c : coverage_) os << ' ' << c.first << '=' << c.second;
  os << "\n";
  if (pass) {
    os << "PASS: " << block_ << ", " << checks_ << " checks, every field matched\n";
    return 0;
  }
  os << "FAIL: ";
  if (mismatches_ > 0) {
    os << mismatches_ << " mismatch" << (mismatches_ == 1 ? "" : "es") << " in " << checks_ << " checks, "
       << first_report_;
  }
  if (checks_ == 0) os << "no checks were made\n";
  if (!holes.empty()) {
    os << (mismatches_ > 0 ? "      " : "") << "coverage points never hit:";
    for (const auto& h : holes) os << ' ' << h;
    os << "\n";
  }
  return 1;
}

}  // namespace nf::tb
