#pragma once
// Progress of a long run on a terminal (stderr): a line rewritten at most ten times a second.
// Silent when stderr is not a terminal, so logs and pipes stay clean.

#include <chrono>
#include <cstdio>
#include <string>

#include <unistd.h>

namespace nf::app {

class TerminalProgress {
 public:
  explicit TerminalProgress(std::string label) : label_(std::move(label)), enabled_(isatty(STDERR_FILENO) != 0) {}
  ~TerminalProgress() { finish(); }
  TerminalProgress(const TerminalProgress&) = delete;
  TerminalProgress& operator=(const TerminalProgress&) = delete;

  void update(int done, int total) {
    if (!enabled_) return;
    const auto now = std::chrono::steady_clock::now();
    if (done < total && now - last_ < std::chrono::milliseconds(100)) return;
    last_ = now;
    const double elapsed = std::chrono::duration<double>(now - start_).count();
    const double eta = done > 0 ? elapsed * (total - done) / done : 0.0;
    std::fprintf(stderr, "\r%s: %d/%d (%3.0f %%), %.1f s elapsed, %.1f s to go   ", label_.c_str(), done, total,
                 100.0 * done / total, elapsed, eta);
    std::fflush(stderr);
    shown_ = true;
  }

  void finish() {
    if (shown_) std::fputc('\n', stderr);
    shown_ = false;
  }

 private:
  std::string label_;
  bool enabled_;
  bool shown_ = false;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
  std::chrono::steady_clock::time_point last_{};
};

}  // namespace nf::app
