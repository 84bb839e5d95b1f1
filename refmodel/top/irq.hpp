#pragma once
// Cycle model of the interrupt block nf_irq (rtl/top/nf_irq.sv), n sources (at most 16):
//   - status_set (combinational, to nf_regs' w1c sys.irq_status set inputs) = event | the rising
//     edges of edge_levels (against their value in the previous clock; that register resets to
//     ones, so a level already high when reset ends is no event);
//   - raw = level (sys.irq_raw), combinational;
//   - irq (the DSP's pin) is registered: high in the clock after (status & enable) != 0.
// outputs(in) gives the combinational outputs for the state and the inputs of this clock.

#include <cstdint>

namespace nf::ref::top {

struct IrqInput {
  std::uint16_t event = 0;   // event_i[N-1:0]
  std::uint16_t edge = 0;    // edge_i
  std::uint16_t level = 0;   // level_i
  std::uint16_t status = 0;  // status_q_i
  std::uint16_t enable = 0;  // enable_q_i
};

struct IrqOutput {
  std::uint16_t status_set = 0;
  std::uint16_t raw = 0;
  bool irq = false;
};

class Irq {
 public:
  explicit Irq(unsigned n = 9) : mask_(static_cast<std::uint16_t>((1u << n) - 1)) { reset(); }
  void reset() {
    edge_q_ = mask_;
    irq_ = false;
  }
  IrqOutput outputs(const IrqInput& in) const {
    IrqOutput o;
    o.status_set = static_cast<std::uint16_t>((in.event | (in.edge & ~edge_q_)) & mask_);
    o.raw = static_cast<std::uint16_t>(in.level & mask_);
    o.irq = irq_;
    return o;
  }
  void tick(const IrqInput& in) {
    edge_q_ = in.edge & mask_;
    irq_ = (in.status & in.enable) != 0;
  }

 private:
  std::uint16_t mask_;
  std::uint16_t edge_q_ = 0;
  bool irq_ = false;
};

}  // namespace nf::ref::top
