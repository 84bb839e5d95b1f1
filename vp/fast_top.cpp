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

  void inputs() {
    m_->rst_ni = p_.rst_n.read();
    m_->emif_ce_ni = p_.emif_ce_n.read();
    m_->emif_oe_ni = p_.emif_oe_n.read();
    m_->emif_we_ni = p_.emif_we_n.read();
    m_->emif_a_i = static_cast<std::uint16_t>(p_.emif_a.read());
    m_->emif_d_i = static_cast<std::uint16_t>(p_.emif_d_i.read());
    m_->fog_rxd_i = p_.fog_rxd.read();
    m_->incl_rxd_i = p_.incl_rxd.read();
    m_->compass_rxd_i = p_.compass_rxd.read();
    m_->gps_rxd_i = p_.gps_rxd.read();
    m_->spare_rxd_i = p_.spare_rxd.read();
    m_->host_rxd_i = p_.host_rxd.read();
    m_->adc_sdo_a_i = p_.adc_sdo_a.read();
    m_->adc_sdo_b_i = p_.adc_sdo_b.read();
    m_->enc_index_i = p_.enc_index.read();
    m_->motor_fault_ni = p_.motor_fault_n.read();
  }
  // Every output in one word, to see a change with one compare.
  std::uint64_t output_word() const {
    return std::uint64_t{m_->emif_d_o} | std::uint64_t{m_->emif_d_oe_o} << 16 | std::uint64_t{m_->emif_wait_o} << 17 |
           std::uint64_t{m_->irq_o} << 18 | std::uint64_t{m_->host_txd_o} << 19 | std::uint64_t{m_->adc_cs_no} << 20 |
           std::uint64_t{m_->adc_sclk_o} << 21 | std::uint64_t{m_->pwm_ah_o} << 22 | std::uint64_t{m_->pwm_al_o} << 23 |
           std::uint64_t{m_->pwm_bh_o} << 24 | std::uint64_t{m_->pwm_bl_o} << 25 |
           std::uint64_t{m_->wdog_expired_o} << 26;
  }
  void outputs() {
    p_.emif_d_o.write(m_->emif_d_o);
    p_.emif_d_oe.write(m_->emif_d_oe_o);
    p_.emif_wait.write(m_->emif_wait_o);
    p_.irq.write(m_->irq_o);
    p_.host_txd.write(m_->host_txd_o);
    p_.adc_cs_n.write(m_->adc_cs_no);
    p_.adc_sclk.write(m_->adc_sclk_o);
    p_.pwm_ah.write(m_->pwm_ah_o);
    p_.pwm_al.write(m_->pwm_al_o);
    p_.pwm_bh.write(m_->pwm_bh_o);
    p_.pwm_bl.write(m_->pwm_bl_o);
    p_.wdog_expired.write(m_->wdog_expired_o);
  }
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
