// The fast engine (top_engine.hpp): Vnf_top in C++ mode, clocked in a C++ loop, synchronized with
// SystemC only at output changes and at other processes' scheduled instants.
#include <algorithm>
#include <cmath>
#include <memory>

// The C++-mode Verilator headers before SystemC's: with SYSTEMC_VERSION defined they would take
// their time from SystemC, which is the SystemC-mode run-time's business, not this model's.
#include <verilated.h>
#include <verilated_fst_c.h>

#include "Vnf_top.h"

#include <systemc>

#include "vp/top_bind.hpp"
#include "vp/top_engine.hpp"

namespace nf::vp {
namespace {

using namespace sc_core;

class FastTop final : public sc_module, public TopEngine {
 public:
  SC_HAS_PROCESS(FastTop);
  FastTop(sc_module_name name, TopPins& pins, const std::string& fst_path)
      : sc_module(name), p_(pins), ctx_(std::make_unique<VerilatedContext>()) {
    if (!fst_path.empty()) ctx_->traceEverOn(true);
    m_ = std::make_unique<Vnf_top>(ctx_.get(), "nf_top");
    if (!fst_path.empty()) {
      fst_ = std::make_unique<VerilatedFstC>();
      m_->trace(fst_.get(), 99);
      fst_->open(fst_path.c_str());
    }
    SC_THREAD(run);
  }
  ~FastTop() override {
    if (fst_) fst_->close();
    m_->final();
  }

  EngineStats stats() const override { return stats_; }
  const char* name() const override { return "fast (Vnf_top, C++ loop synchronized with SystemC)"; }

 private:
  // The longest run without yielding (a bound on how far the FPGA runs ahead when nothing else is
  // scheduled at all: only its own outputs could then wake anybody).
  static constexpr std::uint64_t kMaxChunk = 1u << 20;

  // The pin bindings generated from rtl/top/pins.json (top_bind.hpp).
  void inputs() { top_bind::write_inputs(*m_, p_); }
  std::uint64_t output_word() const { return top_bind::output_word(*m_); }
  void outputs() { top_bind::read_outputs(*m_, p_); }
  void tick() {
    m_->clk_i = 1;
    m_->eval();
    if (fst_) fst_->dump(stats_.cycles * 10000);  // ps
    m_->clk_i = 0;
    m_->eval();
    if (fst_) fst_->dump(stats_.cycles * 10000 + 5000);
    ++stats_.cycles;
  }

  void run() {
    m_->clk_i = 0;
    inputs();
    m_->eval();
    std::uint64_t last = output_word();
    outputs();
    for (;;) {
      // Everything else scheduled at this instant runs first, so this edge sees its writes.
      while (sc_pending_activity_at_current_time()) wait(SC_ZERO_TIME);
      inputs();
      const sc_time horizon = sc_time_to_pending_activity();
      const double h = std::ceil(horizon / kClockPeriod);
      const std::uint64_t n_max =
          h >= static_cast<double>(kMaxChunk) ? kMaxChunk : std::max<std::uint64_t>(1, static_cast<std::uint64_t>(h));
      std::uint64_t n = 0;
      bool changed = false;
      while (n < n_max) {
        tick();
        ++n;
        const std::uint64_t w = output_word();
        if (w != last) {
          last = w;
          changed = true;
          break;
        }
      }
      ++stats_.sync_points;
      wait(static_cast<double>(n) * kClockPeriod);
      if (changed) outputs();
    }
  }

  TopPins& p_;
  std::unique_ptr<VerilatedContext> ctx_;
  std::unique_ptr<Vnf_top> m_;
  std::unique_ptr<VerilatedFstC> fst_;
  EngineStats stats_;
};

}  // namespace

std::unique_ptr<TopEngine> make_top_engine(TopPins& pins, const std::string& fst_path) {
  return std::make_unique<FastTop>("fpga", pins, fst_path);
}

}  // namespace nf::vp
