// The SystemC engine (top_engine.hpp): Vnf_top_sc, nf_top Verilated in SystemC mode, its ports
// bound to the pins, clocked by an sc_clock.
#include <memory>

// The model's header first: it brings SystemC in the way the SystemC-mode run-time expects
// (systemc.h, names global), which <verilated.h> then relies on.
#include "Vnf_top_sc.h"

#include <verilated.h>
#include <verilated_fst_sc.h>

#include <systemc>

#include "vp/top_bind.hpp"
#include "vp/top_engine.hpp"

namespace nf::vp {
namespace {

using namespace sc_core;

class ScTop final : public sc_module, public TopEngine {
 public:
  SC_HAS_PROCESS(ScTop);
  ScTop(sc_module_name name, TopPins& p, const std::string& fst_path)
      : sc_module(name), clk_("clk", kClockPeriod), top_("nf_top"), fst_path_(fst_path) {
    top_.clk_i(clk_);
    top_bind::bind_ports(top_, p);  // every other pin (top_bind.hpp, from rtl/top/pins.json)
    if (!fst_path_.empty()) Verilated::traceEverOn(true);
  }
  ~ScTop() override {
    if (fst_) fst_->close();
  }

  EngineStats stats() const override {
    EngineStats s;
    s.cycles = static_cast<std::uint64_t>(sc_time_stamp() / kClockPeriod);
    return s;
  }
  const char* name() const override { return "sc (Vnf_top_sc, sc_clock)"; }

 private:
  // The trace can only be attached once the model is elaborated.
  void start_of_simulation() override {
    if (fst_path_.empty()) return;
    fst_ = std::make_unique<VerilatedFstSc>();
    top_.trace(fst_.get(), 99);
    fst_->open(fst_path_.c_str());
  }

  sc_clock clk_;
  Vnf_top_sc top_;
  std::string fst_path_;
  std::unique_ptr<VerilatedFstSc> fst_;
};

}  // namespace

std::unique_ptr<TopEngine> make_top_engine(TopPins& pins, const std::string& fst_path) {
  return std::make_unique<ScTop>("fpga", pins, fst_path);
}

}  // namespace nf::vp
