#pragma once
// The testbench base every Verilator testbench builds on (after ZipCPU's TESTB<V>): owns the
// VerilatedContext and the model, drives clk_i and rst_ni, and writes an FST waveform when the
// run-time options ask for one (--trace FILE.fst, from --trace-from CYCLE on). V is the Verilated
// class of a block with `clk_i` and `rst_ni` (active low, asynchronous) ports.
//
// Timing of one tick(): the testbench sets the inputs while the clock is low, tick() evaluates
// them, raises the clock (the edge at which every register takes its input), and lowers it again.
// After tick() the outputs show the registers after that edge. In the waveform, cycle n's inputs
// are at 10n + 8, its rising edge at 10n + 10, the falling edge at 10n + 15 (time unit 1 ns: a
// 100 MHz clock).
//
// In the coverage build (NF_COVERAGE: the block Verilated with --coverage, docs/coverage.md) the
// destructor writes the run's line and toggle counts to <program>.coverage.dat in the working
// directory, unless the run is a selfcheck (--inject-mismatch), whose short run would replace it.
// The counts start when the first reset is asserted: the registers' initial values going to their
// reset values are no toggle the design made; and the registers start at 0 there, not random, so
// that the first load of a register without reset is no toggle of its constant bits either.

#include <verilated.h>
#include <verilated_fst_c.h>
#if NF_VERILATOR_COVERAGE
#include <verilated_cov.h>

#include <string>
#endif

#include <chrono>
#include <cstdint>
#include <iostream>
#include <memory>

#include "testbench/common/options.hpp"

namespace nf::tb {

template <class V>
class Testbench {
 public:
  Testbench(const Options& opt, int argc, char** argv) : opt_(opt), ctx_(std::make_unique<VerilatedContext>()) {
    ctx_->commandArgs(argc, argv);
#if NF_VERILATOR_COVERAGE
    const std::string prog = argc > 0 ? argv[0] : "tb";
    coverage_path_ = prog.substr(prog.find_last_of('/') + 1) + ".coverage.dat";
#endif
    // Registers without reset start with random bits (--x-initial unique), from the run's seed:
    // a design that depends on them shows it as a seed-dependent mismatch. In the coverage build
    // they start at 0: a pipeline register without reset would otherwise count a toggle of every
    // random 1 it starts with on its first load, constant bits included (docs/coverage.md).
#if NF_VERILATOR_COVERAGE
    ctx_->randReset(0);
#else
    ctx_->randReset(2);
#endif
    ctx_->randSeed(static_cast<int>(opt.seed % 2147483647U) + 1);
    if (!opt.trace_path.empty()) ctx_->traceEverOn(true);
    dut_ = std::make_unique<V>(ctx_.get(), "dut");
    if (!opt.trace_path.empty()) {
      trace_ = std::make_unique<VerilatedFstC>();
      dut_->trace(trace_.get(), 99);
      trace_->set_time_unit("1ns");
      trace_->set_time_resolution("1ns");
      trace_->open(opt.trace_path.c_str());
      std::cout << "waveform: " << opt.trace_path << " from cycle " << opt.trace_from << "\n";
    }
    dut_->clk_i = 0;
    dut_->rst_ni = 1;
    dut_->eval();
    start_ = std::chrono::steady_clock::now();
  }

  ~Testbench() {
    if (trace_) trace_->close();
    dut_->final();
#if NF_VERILATOR_COVERAGE
    if (opt_.inject_mismatch == 0) ctx_->coveragep()->write(coverage_path_.c_str());
#endif
  }

  Testbench(const Testbench&) = delete;
  Testbench& operator=(const Testbench&) = delete;

  V& dut() { return *dut_; }
  const V& dut() const { return *dut_; }
  std::uint64_t cycle() const { return cycle_; }

  // One clock cycle (see the timing above).
  void tick() {
    dut_->clk_i = 0;
    dut_->eval();
    dump(10 * cycle_ + 8);
    dut_->clk_i = 1;
    dut_->eval();
    dump(10 * cycle_ + 10);
    dut_->clk_i = 0;
    dut_->eval();
    dump(10 * cycle_ + 15);
    ++cycle_;
  }

  // rst_ni low for `cycles` clocks (asserted at once: the reset is asynchronous), then released
  // while the clock is low, as the top's reset synchronizer does.
  void reset(unsigned cycles = 3) {
    dut_->rst_ni = 0;
    dut_->eval();
#if NF_VERILATOR_COVERAGE
    if (!coverage_started_) ctx_->coveragep()->zero();
    coverage_started_ = true;
#endif
    for (unsigned i = 0; i < cycles; ++i) tick();
    dut_->rst_ni = 1;
    dut_->eval();
  }

  // Simulated clock cycles per second of wall time since construction.
  double cycles_per_second() const {
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    return s > 0 ? static_cast<double>(cycle_) / s : 0.0;
  }

 private:
  void dump(std::uint64_t time) {
    if (trace_ && cycle_ >= opt_.trace_from) trace_->dump(time);
  }

  Options opt_;
  std::unique_ptr<VerilatedContext> ctx_;
  std::unique_ptr<V> dut_;
  std::unique_ptr<VerilatedFstC> trace_;
#if NF_VERILATOR_COVERAGE
  std::string coverage_path_;
  bool coverage_started_ = false;
#endif
  std::uint64_t cycle_ = 0;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace nf::tb
