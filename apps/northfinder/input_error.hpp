#pragma once
// Bad input, reported the one way DESIGN.md asks: one line naming the file, the line and the
// field, and what was expected; the command then exits with status 2.

#include <stdexcept>
#include <string>

namespace nf::app {

inline constexpr int kExitBadInput = 2;

class InputError : public std::runtime_error {
 public:
  // `file` may be empty (a command-line value); `line` 0 means "no line" (the file as a whole).
  InputError(std::string file, int line, std::string field, const std::string& message)
      : std::runtime_error(message), file_(std::move(file)), line_(line), field_(std::move(field)) {}

  const std::string& file() const { return file_; }
  int line() const { return line_; }
  const std::string& field() const { return field_; }

  // "data.json:12: positions[2].pitch_deg: expected a number, got a string"
  std::string one_line() const {
    std::string s;
    if (!file_.empty()) {
      s += file_;
      if (line_ > 0) s += ":" + std::to_string(line_);
      s += ": ";
    }
    if (!field_.empty()) s += field_ + ": ";
    return s + what();
  }

 private:
  std::string file_;
  int line_;
  std::string field_;
};

}  // namespace nf::app
