#pragma once
// The scoreboard every testbench uses: each check compares the DUT's outputs with the model's
// prediction field by field; the first mismatch is kept with everything needed to debug it
// (cycle, sample index, the inputs, every field actual vs predicted) and printed in the verdict.
// verdict() is the program's exit code: 0 only if there were checks, none mismatched, and every
// declared coverage point was hit (a run that exercised nothing cannot pass).

#include <cstdint>
#include <functional>
#include <initializer_list>
#include <iosfwd>
#include <string>
#include <vector>

namespace nf::tb {

struct Field {
  const char* name;
  std::int64_t actual;
  std::int64_t predicted;
};

class Scoreboard {
 public:
  // `inject_mismatch` K > 0 corrupts the prediction of the K-th check (testing the scoreboard).
  explicit Scoreboard(std::string block, std::uint64_t inject_mismatch = 0);

  // Compares one set of outputs. `inputs` describes the stimulus of this check; it is only called
  // on the first mismatch. Returns true when every field matches.
  bool check(std::uint64_t cycle, std::uint64_t index, const std::function<std::string()>& inputs,
             std::initializer_list<Field> fields);

  // Coverage: declare a point (it must be hit at least once), and hit it.
  void declare(const std::string& point);
  void cover(const std::string& point, bool hit = true);

  std::uint64_t checks() const { return checks_; }
  std::uint64_t mismatches() const { return mismatches_; }
  bool ok() const { return mismatches_ == 0; }

  // Prints "PASS: ..." or "FAIL: ..." (with the first mismatch and the coverage holes) and returns
  // the exit code.
  int verdict(std::ostream& os) const;

 private:
  std::string block_;
  std::uint64_t inject_ = 0;
  std::uint64_t checks_ = 0;
  std::uint64_t mismatches_ = 0;
  std::uint64_t first_check_ = 0;
  std::string first_report_;
  std::vector<std::pair<std::string, std::uint64_t>> coverage_;
};

}  // namespace nf::tb
