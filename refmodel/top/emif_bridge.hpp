#pragma once
// Cycle-accurate model of the EMIF bridge nf_emif_bridge (rtl/top/nf_emif_bridge.sv), at the clock
// level of the FPGA side, the RTL's ports as its inputs and outputs. The contract:
//   - ce_n, oe_n, we_n pass a 2-flop synchronizer (reset value 1); an access starts at the first
//     clock where the synchronized ce_n and oe_n (read) or ce_n and we_n with oe_n high (write) are
//     low; the address (and write data) are taken from the pins in that clock, and wait rises at
//     that edge (after the 3rd edge of the strobe);
//   - read: reg_re for the next clock with reg_addr; the register file's answer is taken one clock
//     after reg_re (reg_rdata in the clock after it), loaded into d_o and driven (d_oe); wait falls
//     one clock later (after the 6th edge of the strobe);
//   - write: reg_we for the next clock with reg_addr and reg_wdata; wait falls at that edge (after
//     the 4th);
//   - then the bridge waits for the synchronized strobe (or ce_n) to end: one access per strobe,
//     so exactly one reg_re / reg_we per access however long the strobe;
//   - d_oe = "read data driven" (a register, cleared when the synchronized strobe ends) and the raw
//     pins oe_n = 0 and ce_n = 0: the bus is released in the clock the DSP ends its strobe.
// reg_addr, reg_wdata and d_o are registers without reset: meaningful while reg_re / reg_we / d_oe.
// outputs(pins) gives the outputs for the current state and the pins as they are now (d_oe is the
// one output that depends on the pins without a clock).

#include <cstdint>

namespace nf::ref::top {

struct EmifPins {
  bool ce_n = true;     // emif_ce_ni
  bool oe_n = true;     // emif_oe_ni
  bool we_n = true;     // emif_we_ni
  std::uint16_t a = 0;  // emif_a_i[11:0]
  std::uint16_t d = 0;  // emif_d_i
};

struct EmifBridgeOutput {
  std::uint16_t d = 0;          // emif_d_o
  bool d_oe = false;            // emif_d_oe_o
  bool wait = false;            // emif_wait_o
  bool reg_re = false;          // reg_re_o
  bool reg_we = false;          // reg_we_o
  std::uint16_t reg_addr = 0;   // reg_addr_o
  std::uint16_t reg_wdata = 0;  // reg_wdata_o
};

class EmifBridge {
 public:
  enum class State { kIdle, kRead, kRData, kReady, kWrite, kHold };

  EmifBridge() { reset(); }

  void reset() {
    meta_ = sync_ = 0b111;
    state_ = State::kIdle;
    wait_ = drive_ = false;
  }

  // One clock edge with the pins and the register file's read data as they are before it.
  void tick(const EmifPins& pins, std::uint16_t reg_rdata) {
    const bool ce_n = (sync_ & 4u) != 0, oe_n = (sync_ & 2u) != 0, we_n = (sync_ & 1u) != 0;
    switch (state_) {
      case State::kIdle:
        if (!ce_n && !oe_n) {
          state_ = State::kRead;
          addr_ = pins.a & 0xFFFu;
          wait_ = true;
        } else if (!ce_n && !we_n) {
          state_ = State::kWrite;
          addr_ = pins.a & 0xFFFu;
          wdata_ = pins.d;
          wait_ = true;
        }
        break;
      case State::kRead: state_ = State::kRData; break;
      case State::kRData:
        rdata_ = reg_rdata;
        drive_ = true;
        state_ = State::kReady;
        break;
      case State::kReady:
        wait_ = false;
        state_ = State::kHold;
        break;
      case State::kWrite:
        wait_ = false;
        state_ = State::kHold;
        break;
      case State::kHold:
        if (ce_n || (oe_n && we_n)) {
          drive_ = false;
          state_ = State::kIdle;
        }
        break;
    }
    sync_ = meta_;
    meta_ = static_cast<unsigned>((pins.ce_n << 2) | (pins.oe_n << 1) | pins.we_n);
  }

  EmifBridgeOutput outputs(const EmifPins& pins) const {
    EmifBridgeOutput o;
    o.d = rdata_;
    o.d_oe = drive_ && !pins.oe_n && !pins.ce_n;
    o.wait = wait_;
    o.reg_re = state_ == State::kRead;
    o.reg_we = state_ == State::kWrite;
    o.reg_addr = addr_;
    o.reg_wdata = wdata_;
    return o;
  }

  State state() const { return state_; }

 private:
  unsigned meta_ = 0b111, sync_ = 0b111;  // {ce_n, oe_n, we_n}
  State state_ = State::kIdle;
  bool wait_ = false, drive_ = false;
  std::uint16_t addr_ = 0, wdata_ = 0, rdata_ = 0;
};

}  // namespace nf::ref::top
