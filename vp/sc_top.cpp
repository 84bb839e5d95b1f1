// The SystemC engine (top_engine.hpp): Vnf_top_sc, nf_top Verilated in SystemC mode, its ports
// bound to the pins, clocked by an sc_clock.
#include <memory>

// The model's header first: it brings SystemC in the way the SystemC-mode run-time expects
// (systemc.h, names global), which <verilated.h> then relies on.
#include "Vnf_top_sc.h"

#include <verilated.h>
#include <verilated_fst_sc.h>

#include <systemc>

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
    top_.rst_ni(p.rst_n);
    top_.emif_ce_ni(p.emif_ce_n);
    top_.emif_oe_ni(p.emif_oe_n);
    top_.emif_we_ni(p.emif_we_n);
    top_.emif_a_i(p.emif_a);
    top_.emif_d_i(p.emif_d_i);
    top_.emif_d_o(p.emif_d_o);
    top_.emif_d_oe_o(p.emif_d_oe);
    top_.emif_wait_o(p.emif_wait);
    top_.irq_o(p.irq);
    top_.fog_rxd_i(p.fog_rxd);
    top_.incl_rxd_i(p.incl_rxd);
    top_.compass_rxd_i(p.compass_rxd);
    top_.gps_rxd_i(p.gps_rxd);
    top_.spare_rxd_i(p.spare_rxd);
    top_.host_rxd_i(p.host_rxd);
    top_.host_txd_o(p.host_txd);
    top_.adc_cs_no(p.adc_cs_n);
    top_.adc_sclk_o(p.adc_sclk);
    top_.adc_sdo_a_i(p.adc_sdo_a);
    top_.adc_sdo_b_i(p.adc_sdo_b);
    top_.enc_index_i(p.enc_index);
    top_.pwm_ah_o(p.pwm_ah);
    top_.pwm_al_o(p.pwm_al);
    top_.pwm_bh_o(p.pwm_bh);
    top_.pwm_bl_o(p.pwm_bl);
    top_.motor_fault_ni(p.motor_fault_n);
    top_.wdog_expired_o(p.wdog_expired);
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
