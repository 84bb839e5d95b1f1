#pragma once
// Run-time options every testbench takes, from the command line or the environment:
//   --seed N         (or NF_SEED=N)      random seed; printed at start so a failure can be rerun
//   --trace FILE.fst (or NF_TRACE=FILE)  write an FST waveform (off by default: it is slow)
//   --trace-from C   (or NF_TRACE_FROM)  start the waveform at clock cycle C (look at a mismatch)
//   --samples N                          size of the randomised part (each testbench has a default)
//   --quiet                              only the verdict and the summary lines
//   --inject-mismatch K                  corrupt the prediction of check K on purpose: the run must
//                                        then fail (CTest's rtl.tb.<name>.selfcheck)
// The command line wins over the environment. Without either, the seed is 1.

#include <cstdint>
#include <string>

namespace nf::tb {

struct Options {
  std::uint64_t seed = 1;
  std::string trace_path;        // empty: no waveform
  std::uint64_t trace_from = 0;  // first cycle written to the waveform
  std::uint64_t samples = 0;     // 0: the testbench's default
  bool quiet = false;
  std::uint64_t inject_mismatch = 0;  // 0: off; K: the K-th check (1-based) is corrupted
};

// Parses the options (exits with status 2 and a usage line on a bad argument) and prints
// "<name>: seed N (rerun: NF_SEED=N <argv0>)".
Options parse_options(int argc, char** argv, const char* name);

}  // namespace nf::tb
